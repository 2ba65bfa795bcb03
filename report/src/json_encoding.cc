#include "umbra/report/json_encoding.h"

namespace umbra::report {
namespace {

nlohmann::json OptionalJson(const std::optional<Vec2>& v) {
  return v ? ToJson(*v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json ConstraintsToJson(const std::vector<ActiveConstraint>& constraints,
                                 const std::vector<RobotId>& ids) {
  nlohmann::json out = nlohmann::json::array();
  for (const ActiveConstraint& a : constraints) {
    const bool edge = a.ref.kind == ConstraintRef::Kind::kEdge;
    out.push_back({{"kind", edge ? "edge" : "robot"},
                   {edge ? "edge" : "robot", edge ? a.ref.index : ids.at(a.ref.index).value()},
                   {"multiplier", a.multiplier},
                   {"gap_m", a.gap_m}});
  }
  return out;
}

nlohmann::json ContactIds(const std::vector<int>& contacts, const std::vector<RobotId>& ids) {
  nlohmann::json out = nlohmann::json::array();
  for (int j : contacts) out.push_back(ids.at(j).value());
  return out;
}

nlohmann::json ToJson(const Vec2& v) { return nlohmann::json::array({v.x(), v.y()}); }

nlohmann::json ToJson(const ConvexPolygon& polygon) {
  nlohmann::json ring = nlohmann::json::array();
  for (const Vec2& v : polygon.vertices()) ring.push_back(ToJson(v));
  return ring;
}

nlohmann::json EvaluationToJson(const std::vector<RobotId>& ids, const std::vector<Vec2>& positions,
                                const Evaluation& evaluation,
                                const std::vector<AgentControl>& controls) {
  nlohmann::json agents = nlohmann::json::array();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const AgentTerms& a = evaluation.agents[i];
    const AgentControl& c = controls[i];
    agents.push_back({
        {"id", ids[i].value()},
        {"position", ToJson(positions[i])},
        {"cell", ToJson(a.cell)},
        {"mass1", a.interest.mass},
        {"centroid1", OptionalJson(a.interest.Centroid())},
        {"mass2", a.avoid.mass},
        {"centroid2", OptionalJson(a.avoid.Centroid())},
        {"gradient", ToJson(a.gradient)},
        {"direction", ToJson(c.projection.direction)},
        {"active_edges", c.projection.active_edges},
        {"multipliers", c.projection.multipliers},
        {"contacts", ContactIds(c.contacts, ids)},
        {"constraints", ConstraintsToJson(c.constraints, ids)},
        {"cluster_size", c.cluster_size},
        {"kkt", c.projection.kkt},
        {"zeta", a.zeta ? nlohmann::json(*a.zeta) : nlohmann::json(nullptr)},
        {"residual", OptionalJson(a.residual)},
        {"normalized_direction_m", c.normalized_direction_m},
        {"point_exposure", a.point_exposure},
        {"point_exposure_gradient", ToJson(a.point_exposure_gradient)},
    });
  }
  return {{"H", evaluation.H},
          {"coverage", evaluation.coverage},
          {"exposure", evaluation.exposure},
          {"point_exposure", evaluation.point_exposure},
          {"J", evaluation.J},
          {"agents", agents}};
}

}  // namespace umbra::report
