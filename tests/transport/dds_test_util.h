// Helpers shared by the DDS tests: loopback-only participants and collectors
// that let a test wait on a condition with a deadline (never a sleep).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "umbra/transport/participant.h"

namespace umbra::transport::test_util {

/// Deadline of every wait in the DDS tests.
inline constexpr std::chrono::seconds kDeadline{10};

/// Options for a participant that stays on this host (loopback UDP and SHM),
/// whatever UMBRA_TRANSPORT says.
inline ParticipantOptions LocalOptions(int domain_id, const std::string& name) {
  setenv("SKIP_DEFAULT_XML_FILE", "1", 0);
  ParticipantOptions options;
  options.domain_id = domain_id;
  options.name = name;
  options.profile = kLocalProfile;
  return options;
}

/// Records what a Reader reports (the decoded values), and waits for it.
template <class Msg>
class Collector {
 public:
  ReaderCallbacks<Msg> callbacks() {
    ReaderCallbacks<Msg> c;
    c.on_data = [this](const SampleOf<Msg>& sample, const SampleMeta& meta) {
      Update([&] {
        samples_.push_back(sample);
        metas_.push_back(meta);
      });
    };
    c.on_rejected = [this](const std::string& why, const SampleMeta&) {
      Update([&] { rejected_.push_back(why); });
    };
    c.on_writer_lost = [this](const WriterLoss& loss) { Update([&] { losses_.push_back(loss); }); };
    return c;
  }

  /// Waits until `predicate(*this)` holds, for at most `timeout`.
  bool WaitUntil(const std::function<bool(const Collector&)>& predicate,
                 std::chrono::milliseconds timeout = kDeadline) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return predicate(*this); });
  }

  // Accessors for predicates (called with the lock held) and for the test
  // body once a wait has returned.
  const std::vector<SampleOf<Msg>>& samples() const { return samples_; }
  const std::vector<SampleMeta>& metas() const { return metas_; }
  const std::vector<std::string>& rejected() const { return rejected_; }
  const std::vector<WriterLoss>& losses() const { return losses_; }

  /// Copies taken under the lock, for use while callbacks may still arrive.
  std::vector<SampleOf<Msg>> SamplesCopy() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return samples_;
  }
  std::vector<SampleMeta> MetasCopy() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return metas_;
  }
  std::vector<WriterLoss> LossesCopy() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return losses_;
  }

 private:
  template <class F>
  void Update(F&& f) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      f();
    }
    changed_.notify_all();
  }

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<SampleOf<Msg>> samples_;
  std::vector<SampleMeta> metas_;
  std::vector<std::string> rejected_;
  std::vector<WriterLoss> losses_;
};

}  // namespace umbra::transport::test_util
