#include "field_filter.h"

#include <atomic>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>

#include "umbra/transport/endpoint.h"

namespace umbra::transport::internal {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
using Payload = dds::IContentFilter::SerializedPayload;

// Offsets in a serialized sample: a 4-byte encapsulation header, then the
// members in IDL order with CDR alignment counted from the end of the header.
// Every keyed type starts with `long id`; AgentState continues with
// `unsigned long mission_version`, `double x`, `double y` (messages.idl).
constexpr std::size_t kIdOffset = 4;
constexpr std::size_t kXOffset = 4 + 8;
constexpr std::size_t kYOffset = 4 + 16;

bool LittleEndian(const Payload& p) { return p.data[1] & 0x01; }

template <class T>
std::optional<T> Read(const Payload& p, std::size_t offset) {
  if (p.data == nullptr || p.length < offset + sizeof(T)) return std::nullopt;
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, p.data + offset, sizeof(T));
  if (LittleEndian(p) != (std::endian::native == std::endian::little)) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  }
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

std::optional<double> ParseDouble(const char* text) {
  if (text == nullptr || *text == '\0') return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (*end != '\0' || !std::isfinite(value)) return std::nullopt;
  return value;
}

class BoxFilter final : public dds::IContentFilter {
 public:
  bool Set(const dds::IContentFilterFactory::ParameterSeq& p) {
    if (p.length() != 4) return false;
    const auto lo_x = ParseDouble(p[0]), hi_x = ParseDouble(p[1]);
    const auto lo_y = ParseDouble(p[2]), hi_y = ParseDouble(p[3]);
    if (!lo_x || !hi_x || !lo_y || !hi_y || *lo_x > *hi_x || *lo_y > *hi_y) return false;
    std::lock_guard lock(mutex_);
    lo_x_ = *lo_x, hi_x_ = *hi_x, lo_y_ = *lo_y, hi_y_ = *hi_y;
    return true;
  }
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&,
                const GUID_t&) const override {
    const auto x = Read<double>(payload, kXOffset);
    const auto y = Read<double>(payload, kYOffset);
    if (!x || !y) return true;  // let the reader's validation reject it
    std::lock_guard lock(mutex_);
    return *x >= lo_x_ && *x <= hi_x_ && *y >= lo_y_ && *y <= hi_y_;
  }

 private:
  mutable std::mutex mutex_;
  double lo_x_ = 0, hi_x_ = 0, lo_y_ = 0, hi_y_ = 0;
};

class IdFilter final : public dds::IContentFilter {
 public:
  bool Set(const dds::IContentFilterFactory::ParameterSeq& p) {
    if (p.length() != 1 || p[0] == nullptr) return false;
    char* end = nullptr;
    const long id = std::strtol(p[0], &end, 10);
    if (*p[0] == '\0' || *end != '\0' || id <= 0 || id > INT32_MAX) return false;
    id_ = static_cast<std::int32_t>(id);
    return true;
  }
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&,
                const GUID_t&) const override {
    const auto id = Read<std::int32_t>(payload, kIdOffset);
    return !id || *id == id_.load();
  }

 private:
  std::atomic<std::int32_t> id_{0};
};

// IContentFilter has no virtual destructor: delete through the real type.
void DeleteFilter(dds::IContentFilter* filter) {
  if (auto* box = dynamic_cast<BoxFilter*>(filter)) {
    delete box;
  } else if (auto* id = dynamic_cast<IdFilter*>(filter)) {
    delete id;
  }
}

// Reuses `instance` if it is a Filter, else makes one; sets its parameters.
template <class Filter>
ReturnCode_t Configure(const dds::IContentFilterFactory::ParameterSeq& parameters,
                       dds::IContentFilter*& instance) {
  auto* existing = dynamic_cast<Filter*>(instance);
  auto* filter = existing != nullptr ? existing : new Filter;
  if (!filter->Set(parameters)) {
    if (existing == nullptr) delete filter;
    return ReturnCode_t::RETCODE_BAD_PARAMETER;
  }
  if (existing == nullptr) {
    DeleteFilter(instance);  // one of the other kind, replaced
    instance = filter;
  }
  return ReturnCode_t::RETCODE_OK;
}

}  // namespace

bool IsFieldFilterExpression(const std::string& expression) {
  return expression == kBoxFilterExpression || expression == kIdFilterExpression;
}

FieldFilterFactory& FieldFilterFactory::Instance() {
  static FieldFilterFactory factory;
  return factory;
}

ReturnCode_t FieldFilterFactory::create_content_filter(const char* /*filter_class_name*/,
                                                       const char* type_name,
                                                       const dds::TopicDataType* /*data_type*/,
                                                       const char* filter_expression,
                                                       const ParameterSeq& filter_parameters,
                                                       dds::IContentFilter*& filter_instance) {
  // A null expression keeps the filter's own (a change of parameters only).
  const bool box = filter_expression != nullptr
                       ? std::strcmp(filter_expression, kBoxFilterExpression) == 0
                       : dynamic_cast<BoxFilter*>(filter_instance) != nullptr;
  const bool id = !box && (filter_expression != nullptr
                               ? std::strcmp(filter_expression, kIdFilterExpression) == 0
                               : dynamic_cast<IdFilter*>(filter_instance) != nullptr);
  if (box && std::strcmp(type_name, "umbra::msg::AgentState") != 0)
    return ReturnCode_t::RETCODE_BAD_PARAMETER;
  if (box) return Configure<BoxFilter>(filter_parameters, filter_instance);
  if (id) return Configure<IdFilter>(filter_parameters, filter_instance);
  return ReturnCode_t::RETCODE_BAD_PARAMETER;
}

ReturnCode_t FieldFilterFactory::delete_content_filter(const char* /*filter_class_name*/,
                                                       dds::IContentFilter* filter_instance) {
  DeleteFilter(filter_instance);
  return ReturnCode_t::RETCODE_OK;
}

}  // namespace umbra::transport::internal
