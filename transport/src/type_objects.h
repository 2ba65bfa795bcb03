// The IDL's TypeObjects, registered with Fast DDS.
#pragma once

namespace umbra::transport::internal {

/// Registers the TypeObjects of messages.idl, once per process. They must be
/// registered before a ContentFilteredTopic is created (the SQL filter
/// resolves field names through them).
void RegisterTypeObjectsOnce();

}  // namespace umbra::transport::internal
