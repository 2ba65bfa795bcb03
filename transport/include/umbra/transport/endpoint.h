// Writers and readers of one topic, behind small interfaces so that apps can
// be tested with a mock instead of a DDS participant.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "umbra/core/robot_id.h"

namespace umbra::transport {

/// Metadata of a received sample.
struct SampleMeta {
  std::string writer_guid;              ///< the DataWriter's GUID, as Fast DDS prints it
  std::int64_t source_stamp_ns = 0;     ///< writer's clock at write(), ns since the epoch
  std::int64_t reception_stamp_ns = 0;  ///< reader's clock at reception, ns since the epoch
};

/// Why a remote writer stopped counting.
enum class LossReason {
  kLivelinessLost,  ///< its lease expired: the process died or hangs (about one lease late)
  kUnmatched,       ///< it was deleted, or its participant left or was dropped
};

/// A remote writer that is gone, and the robots whose samples it last wrote.
struct WriterLoss {
  std::string writer_guid;
  std::vector<RobotId> ids;  ///< sorted; empty for unkeyed topics or a silent writer
  LossReason reason = LossReason::kUnmatched;
};

/// The value a Reader of `Msg` delivers: SampleType<msg::Pose>::type is
/// PoseSample (specialised in samples.h).
template <class Msg>
struct SampleType;
template <class Msg>
using SampleOf = typename SampleType<Msg>::type;

/// What a Reader reports. Every callback is optional.
///
/// Threading: callbacks run on Fast DDS threads, never on the caller's. The
/// callbacks of one Reader are serialised (never concurrent with each other);
/// those of different Readers may run concurrently. They must not block for
/// long and must not destroy their own Reader.
template <class Msg>
struct ReaderCallbacks {
  /// A sample that Decode (convert.h) accepted, as its value.
  std::function<void(const SampleOf<Msg>&, const SampleMeta&)> on_data;
  /// A sample that Decode refused, with the reason. It is not delivered.
  std::function<void(const std::string& why, const SampleMeta&)> on_rejected;
  /// A writer lost liveliness or was unmatched. Reported once per writer until
  /// it sends again.
  std::function<void(const WriterLoss&)> on_writer_lost;
};

/// An optional SQL-like content filter (DDS ContentFilteredTopic), e.g.
/// "x > %0 AND x < %1 AND y > %2 AND y < %3" with four parameters.
/// The two expressions below are Umbra's own filter class, evaluated straight
/// from the serialized sample (tens of nanoseconds, and safe to re-parameterise
/// while samples arrive); any other expression goes to Fast DDS's DDS-SQL.
struct ContentFilter {
  std::string expression;
  std::vector<std::string> parameters;
};

/// DDS partition names; writers and readers match when a name of one matches
/// a name of the other (`*` and `?` are wildcards). Empty: the default.
using Partitions = std::vector<std::string>;

/// AgentState inside a box: parameters x_lo, x_hi, y_lo, y_hi (metres).
inline constexpr const char* kBoxFilterExpression = "x >= %0 AND x <= %1 AND y >= %2 AND y <= %3";
/// A keyed sample (AgentState, Pose, VelocityCommand, IdClaim) of one robot:
/// parameter the robot id.
inline constexpr const char* kIdFilterExpression = "id = %0";

/// Publishes samples of one topic.
template <class Msg>
class Writer {
 public:
  virtual ~Writer() = default;
  /// Publishes `sample`. Returns false when DDS refuses it. Thread-safe.
  virtual bool Write(const Msg& sample) = 0;
  /// The number of readers currently matched.
  virtual std::size_t matched_readers() const = 0;
  /// Blocks until at least `count` readers match or `timeout` passes.
  /// Returns whether they matched.
  virtual bool WaitForReaders(std::size_t count, std::chrono::milliseconds timeout) const = 0;
  /// Blocks until every matched reliable reader acknowledged what was written,
  /// or `timeout` passes. Returns whether they all did; a writer that cannot
  /// tell (a test double) returns false.
  virtual bool WaitForAcknowledgments(std::chrono::milliseconds /*timeout*/) { return false; }
  /// Moves the writer to other DDS partitions (a discovery round: readers
  /// match or unmatch it once they hear of it). Only for a writer created
  /// with partitions; throws std::logic_error otherwise, std::invalid_argument
  /// if DDS rejects the names.
  virtual void SetPartitions(const std::vector<std::string>& /*names*/) {
    throw std::logic_error("SetPartitions: this writer was created without partitions");
  }
};

/// Receives samples of one topic through ReaderCallbacks.
template <class Msg>
class Reader {
 public:
  virtual ~Reader() = default;
  /// The number of writers currently matched.
  virtual std::size_t matched_writers() const = 0;
  /// Blocks until at least `count` writers match or `timeout` passes.
  virtual bool WaitForWriters(std::size_t count, std::chrono::milliseconds timeout) const = 0;
  /// Replaces the filter's parameters (e.g. a new bounding box). Throws
  /// std::logic_error without a filter, std::invalid_argument if DDS rejects them.
  virtual void SetFilterParameters(const std::vector<std::string>& parameters) = 0;
  /// As Writer::SetPartitions, for a reader created with partitions.
  virtual void SetPartitions(const std::vector<std::string>& /*names*/) {
    throw std::logic_error("SetPartitions: this reader was created without partitions");
  }
};

}  // namespace umbra::transport
