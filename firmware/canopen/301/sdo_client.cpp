#include "canopen/301/sdo_client.hpp"

#include "canopen/301/cob_id.hpp"

namespace skid::canopen {

const char* to_string(SdoStatus s) {
  switch (s) {
    case SdoStatus::kPending: return "pending";
    case SdoStatus::kOk: return "ok";
    case SdoStatus::kServerAbort: return "aborted by server";
    case SdoStatus::kTimeout: return "timed out";
    case SdoStatus::kProtocolError: return "protocol error";
  }
  return "?";
}

bool is_missing_object_abort(SdoAbortCode code) {
  return code == sdo_abort::kObjectDoesNotExist || code == sdo_abort::kSubIndexDoesNotExist;
}

bool SdoClient::start(const SdoRequest& r, std::uint64_t now_us, FrameSink& sink) {
  if (busy_ || !is_valid_node_id(r.node)) return false;
  if (r.direction == SdoDirection::kWrite && (r.size < 1 || r.size > 4)) return false;
  if (r.direction == SdoDirection::kRead && r.size > 4) return false;
  result_ = SdoResult{};
  result_.request = r;
  busy_ = true;
  started_us_ = now_us;
  // No transmit deadline: a request that does not go out ends in the SDO timeout.
  sink.send(r.direction == SdoDirection::kWrite ? encode_sdo_download_request(r.node, r.index, r.sub, r.value, r.size)
                                                : encode_sdo_upload_request(r.node, r.index, r.sub),
            hal::kNoTxDeadline);
  return true;
}

void SdoClient::finish(SdoStatus status, SdoAbortCode code) {
  busy_ = false;
  result_.status = status;
  result_.abort_code = code;
}

void SdoClient::abort(SdoAbortCode code, SdoStatus status, FrameSink& sink) {
  const SdoRequest& r = result_.request;
  sink.send(encode_sdo_abort(r.node, true, r.index, r.sub, code), hal::kNoTxDeadline);
  if (status == SdoStatus::kTimeout) {
    timed_out_valid_ = true;
    timed_out_node_ = r.node;
    timed_out_index_ = r.index;
    timed_out_sub_ = r.sub;
  }
  finish(status, code);
}

bool SdoClient::on_frame(const hal::CanFrame& frame, FrameSink& sink) {
  if (!busy_) return false;
  const SdoRequest& r = result_.request;
  SdoFrame rsp;
  if (!decode_sdo_response(frame, r.node, rsp)) return false;
  if (timed_out_valid_ && timed_out_node_ == r.node && timed_out_index_ == rsp.index && timed_out_sub_ == rsp.sub &&
      (rsp.index != r.index || rsp.sub != r.sub)) {
    ++late_responses_;  // the answer to a transfer that timed out, not to this one
    return true;
  }
  if (rsp.kind == SdoFrameKind::kAbort) {
    // An abort names the multiplexer of the transfer; one for another object is still the server
    // ending our transfer (there is only one per server channel).
    finish(SdoStatus::kServerAbort, rsp.value);
    return true;
  }
  if (rsp.index != r.index || rsp.sub != r.sub) {
    abort(sdo_abort::kGeneralError, SdoStatus::kProtocolError, sink);
    return true;
  }
  if (r.direction == SdoDirection::kWrite) {
    if (rsp.kind != SdoFrameKind::kDownloadResponse) {
      abort(sdo_abort::kCommandSpecifier, SdoStatus::kProtocolError, sink);
      return true;
    }
    finish(SdoStatus::kOk, 0);
    return true;
  }
  if (rsp.kind != SdoFrameKind::kUploadResponse) {
    abort(sdo_abort::kCommandSpecifier, SdoStatus::kProtocolError, sink);
    return true;
  }
  result_.value = rsp.value;
  result_.size = rsp.size;
  if (r.size != 0 && rsp.size != 0 && rsp.size != r.size) {
    // The transfer is complete at the server, so no abort is sent; the result names the mismatch.
    finish(SdoStatus::kProtocolError, rsp.size > r.size ? sdo_abort::kLengthTooHigh : sdo_abort::kLengthTooLow);
    return true;
  }
  finish(SdoStatus::kOk, 0);
  return true;
}

void SdoClient::process(std::uint64_t now_us, FrameSink& sink) {
  if (busy_ && now_us > started_us_ && now_us - started_us_ > timeout_us_)
    abort(sdo_abort::kTimeout, SdoStatus::kTimeout, sink);
}

bool SdoScriptBase::add(const SdoRequest& r) {
  if (r.direction == SdoDirection::kWrite && r.size >= 1 && r.size < 4 && (r.value >> (8u * r.size)) != 0) {
    if (!out_of_range_) bad_ = r;
    out_of_range_ = true;
    return false;
  }
  if (count_ >= capacity_) {
    overflow_ = true;
    return false;
  }
  requests_[count_] = r;
  results_[count_] = SdoResult{};
  results_[count_].request = r;
  ++count_;
  return true;
}

SdoRequest SdoScriptBase::write_request(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                                        std::uint8_t size) {
  SdoRequest r;
  r.node = node;
  r.index = index;
  r.sub = sub;
  r.direction = SdoDirection::kWrite;
  r.value = value;
  r.size = size;
  return r;
}

bool SdoScriptBase::add_write(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                              std::uint8_t size) {
  return add(write_request(node, index, sub, value, size));
}

bool SdoScriptBase::add_optional_write(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                                       std::uint8_t size) {
  SdoRequest r = write_request(node, index, sub, value, size);
  r.optional = true;
  return add(r);
}

std::size_t SdoScriptBase::find(std::uint16_t index, std::uint8_t sub, std::size_t from) const {
  for (std::size_t i = from; i < count_; ++i)
    if (requests_[i].index == index && requests_[i].sub == sub) return i;
  return count_;
}

bool SdoScriptBase::add_read(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint8_t size) {
  SdoRequest r;
  r.node = node;
  r.index = index;
  r.sub = sub;
  r.direction = SdoDirection::kRead;
  r.size = size;
  return add(r);
}

void SdoScriptRunner::start(SdoScriptBase& script, std::uint64_t now_us, FrameSink& sink, std::size_t first) {
  script_ = &script;
  index_ = first;
  if (script.overflowed() || script.out_of_range()) {
    status_ = SdoScriptStatus::kFailed;
    return;
  }
  status_ = SdoScriptStatus::kRunning;
  if (index_ >= script.size()) {
    status_ = SdoScriptStatus::kDone;
    return;
  }
  attempts_ = 0;
  if (!send_current(now_us, sink)) status_ = SdoScriptStatus::kFailed;
}

bool SdoScriptRunner::send_current(std::uint64_t now_us, FrameSink& sink) {
  ++attempts_;
  return client_.start(script_->request(index_), now_us, sink);
}

void SdoScriptRunner::advance(std::uint64_t now_us, FrameSink& sink) {
  if (!client_.done()) return;
  SdoResult& result = script_->result(index_);
  result = client_.result();
  result.attempts = attempts_;
  if (result.status == SdoStatus::kTimeout && attempts_ <= retries_) {
    ++retries_used_;
    if (!send_current(now_us, sink)) status_ = SdoScriptStatus::kFailed;
    return;
  }
  if (result.status == SdoStatus::kServerAbort && result.request.optional && is_missing_object_abort(result.abort_code))
    result.skipped = true;
  if (!result.ok() && !result.skipped) {
    status_ = SdoScriptStatus::kFailed;
    return;
  }
  ++index_;
  if (index_ >= script_->size()) {
    status_ = SdoScriptStatus::kDone;
    return;
  }
  attempts_ = 0;
  if (!send_current(now_us, sink)) status_ = SdoScriptStatus::kFailed;
}

bool SdoScriptRunner::on_frame(const hal::CanFrame& frame, std::uint64_t now_us, FrameSink& sink) {
  if (status_ != SdoScriptStatus::kRunning) return false;
  if (!client_.on_frame(frame, sink)) return false;
  advance(now_us, sink);
  return true;
}

void SdoScriptRunner::process(std::uint64_t now_us, FrameSink& sink) {
  if (status_ != SdoScriptStatus::kRunning) return;
  client_.process(now_us, sink);
  advance(now_us, sink);
}

const SdoResult* SdoScriptRunner::failed_result() const {
  if (status_ != SdoScriptStatus::kFailed || script_ == nullptr || index_ >= script_->size()) return nullptr;
  return &script_->result(index_);
}

}  // namespace skid::canopen
