// libFuzzer target: bytes off the wire go through the generated CDR
// deserialisers and then the sample validators (transport/convert.h). Nothing
// may crash, and a sample that IsValid accepts must carry only finite numbers.
#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "umbra/transport/convert.h"

namespace {

template <class Msg>
bool Decode(const std::uint8_t* data, std::size_t size, Msg* out) {
  std::vector<char> copy(data, data + size);
  eprosima::fastcdr::FastBuffer buffer(copy.data(), copy.size());
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                             eprosima::fastcdr::Cdr::DDS_CDR);
  try {
    out->deserialize(cdr);
    return true;
  } catch (const std::exception&) {
    return false;  // truncated or malformed: Fast DDS drops such samples
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t which = data[0] % 5;
  ++data;
  --size;
  std::string why;
  using namespace umbra;
  switch (which) {
    case 0: {
      msg::AgentState s;
      if (Decode(data, size, &s) && transport::IsValid(s, &why)) {
        if (!std::isfinite(s.x()) || !std::isfinite(s.y()) || !std::isfinite(s.vx())) std::abort();
      }
      break;
    }
    case 1: {
      msg::Pose p;
      if (Decode(data, size, &p) && transport::IsValid(p, &why)) {
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || p.id() <= 0) std::abort();
      }
      break;
    }
    case 2: {
      msg::VelocityCommand c;
      if (Decode(data, size, &c) && transport::IsValid(c, &why)) {
        if (!std::isfinite(c.vx()) || !std::isfinite(c.vy())) std::abort();
      }
      break;
    }
    case 3: {
      msg::Mission m;
      if (Decode(data, size, &m) && transport::IsValid(m, &why)) {
        transport::FromMessage(m);  // IsValid promised this does not throw
      }
      break;
    }
    case 4: {
      msg::SupervisorCommand c;
      if (Decode(data, size, &c)) transport::IsValid(c, &why);
      break;
    }
  }
  return 0;
}
