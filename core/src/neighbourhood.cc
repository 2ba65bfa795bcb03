#include "umbra/core/neighbourhood.h"

#include <algorithm>

#include "umbra/core/voronoi.h"

namespace umbra {

Box UnboundedBox() {
  return {Vec2(-kUnboundedBox_m, -kUnboundedBox_m), Vec2(kUnboundedBox_m, kUnboundedBox_m)};
}

Box SquareAround(const Vec2& center, double half_width_m) {
  const Vec2 half(half_width_m, half_width_m);
  return {center - half, center + half};
}

bool Contains(const Box& outer, const Box& inner) {
  return outer.lo.x() <= inner.lo.x() && outer.lo.y() <= inner.lo.y() && inner.hi.x() <= outer.hi.x() &&
         inner.hi.y() <= outer.hi.y();
}

bool Contains(const Box& box, const Vec2& point) { return Contains(box, Box{point, point}); }

Box Intersection(const Box& a, const Box& b) { return {a.lo.cwiseMax(b.lo), a.hi.cwiseMin(b.hi)}; }

Box CertificateBox(const ConvexPolygon& cell, const Vec2& site) {
  return SquareAround(site, CertificateRadius(cell, site));
}

}  // namespace umbra
