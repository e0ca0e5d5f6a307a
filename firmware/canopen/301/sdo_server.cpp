#include "canopen/301/sdo_server.hpp"

namespace skid::canopen {

bool SdoServer::on_frame(const hal::CanFrame& frame, FrameSink& sink) {
  SdoFrame req;
  if (!decode_sdo_request(frame, node_, req)) return false;
  ++requests_;
  SdoAbortCode abort = sdo_abort::kNone;
  switch (req.kind) {
    case SdoFrameKind::kDownloadRequest:
      abort = od_.write(req.index, req.sub, req.value, req.size);
      if (abort == sdo_abort::kNone) sink.send(encode_sdo_download_response(node_, req.index, req.sub), hal::kNoTxDeadline);
      break;
    case SdoFrameKind::kUploadRequest: {
      std::uint32_t value = 0;
      std::uint8_t size = 0;
      abort = od_.read(req.index, req.sub, value, size);
      if (abort == sdo_abort::kNone) sink.send(encode_sdo_upload_response(node_, req.index, req.sub, value, size), hal::kNoTxDeadline);
      break;
    }
    case SdoFrameKind::kAbort:
      return true;  // nothing in progress on an expedited server
    default:
      abort = sdo_abort::kCommandSpecifier;
      break;
  }
  if (abort != sdo_abort::kNone) {
    sink.send(encode_sdo_abort(node_, false, req.index, req.sub, abort), hal::kNoTxDeadline);
    ++aborts_sent_;
  }
  return true;
}

}  // namespace skid::canopen
