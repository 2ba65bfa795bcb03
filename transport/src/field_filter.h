// Umbra's content filter class: the box and id filters the agents use,
// evaluated on the serialized sample without deserialising it.
#pragma once

#include <fastdds/dds/topic/IContentFilterFactory.hpp>
#include <string>

namespace umbra::transport::internal {

/// The filter class name every Umbra participant registers; a writer filters
/// for a reader only if its own participant knows the reader's class.
inline constexpr const char* kFieldFilterClass = "UMBRA_FIELDS";

/// Whether `expression` is one of the expressions of kFieldFilterClass.
bool IsFieldFilterExpression(const std::string& expression);

/// Makes and re-parameterises the filters. Fast DDS 2.9 re-parameterises a
/// filter in place while its receive threads evaluate it (DDS-SQL filters
/// crashed agents that way), so these filters guard their parameters.
class FieldFilterFactory final : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(
      const char* filter_class_name, const char* type_name,
      const eprosima::fastdds::dds::TopicDataType* data_type, const char* filter_expression,
      const ParameterSeq& filter_parameters,
      eprosima::fastdds::dds::IContentFilter*& filter_instance) override;
  ReturnCode_t delete_content_filter(
      const char* filter_class_name,
      eprosima::fastdds::dds::IContentFilter* filter_instance) override;

  /// The factory every participant registers (stateless, lives forever).
  static FieldFilterFactory& Instance();
};

}  // namespace umbra::transport::internal
