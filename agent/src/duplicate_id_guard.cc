#include "umbra/agent/duplicate_id_guard.h"

#include <utility>

#include "umbra/core/check.h"

namespace umbra::agent {

DuplicateIdGuard::DuplicateIdGuard(std::string own_writer_guid, double startup_s)
    : own_writer_guid_(std::move(own_writer_guid)), startup_s_(startup_s) {
  RequireFiniteNonNegative("DuplicateIdGuard startup_s", startup_s);
}

void DuplicateIdGuard::OnPublished(std::uint64_t seq, double now_s) {
  published_seq_ = seq;
  if (!first_published_s_) first_published_s_ = now_s;
}

bool DuplicateIdGuard::Starting(double now_s) const {
  return !first_published_s_ || now_s - *first_published_s_ <= startup_s_;
}

bool DuplicateIdGuard::MustYield(std::uint64_t seq, const std::string& writer_guid,
                                 double now_s) const {
  if (!Starting(now_s)) return false;
  return seq > published_seq_ || (seq == published_seq_ && writer_guid < own_writer_guid_);
}

}  // namespace umbra::agent
