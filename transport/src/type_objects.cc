// A translation unit of its own: messagesTypeObject.h opens
// `using namespace eprosima::fastrtps::types;` at global scope, whose
// operator== templates make Eigen's enum comparisons ambiguous in C++20, and
// it breaks fastcdr/Cdr.h if Cdr.h comes after it (idl/CMakeLists.txt).
#include "type_objects.h"

#include <mutex>

#include "umbra/idl/messagesTypeObject.h"

namespace umbra::transport::internal {

void RegisterTypeObjectsOnce() {
  static std::once_flag once;
  std::call_once(once, [] { registermessagesTypes(); });
}

}  // namespace umbra::transport::internal
