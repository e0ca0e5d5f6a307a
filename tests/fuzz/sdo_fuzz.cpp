// libFuzzer target: the expedited SDO server (over a dictionary with the PDO write rules the drives use)
// and the SDO client (a transfer started by an operation record, then fed frames and time). Invariants:
// the server answers each request addressed to it with exactly one frame on 0x580 + node (a client's
// abort gets none) and never answers anything else; the client finishes each transfer once, with a
// result whose request is the one it was given, and a read that succeeds has the size it announced.
#include <cstddef>
#include <cstdint>

#include "canopen/301/object_dictionary.hpp"
#include "canopen/301/pdo.hpp"
#include "canopen/301/sdo.hpp"
#include "canopen/301/sdo_client.hpp"
#include "canopen/301/sdo_server.hpp"
#include "canopen/frame_sink.hpp"
#include "fuzz_input.hpp"

using namespace skid;
using namespace skid::canopen;

namespace {

constexpr std::uint8_t kServerNode = 4;

OdEntry g_entries[] = {
    {0x1017, 0, 2, OdAccess::kReadWrite, false, 0},    {0x6041, 0, 2, OdAccess::kReadOnly, true, 0x0250},
    {0x6060, 0, 1, OdAccess::kReadWrite, false, 0},    {0x6072, 0, 2, OdAccess::kReadWrite, false, 1000},
    {0x6076, 0, 4, OdAccess::kReadOnly, false, 30000}, {0x2100, 0, 4, OdAccess::kWriteOnly, false, 0},
    {0x1400, 0, 1, OdAccess::kReadOnly, false, 2},     {0x1400, 1, 4, OdAccess::kReadWrite, false, 0x204},
    {0x1400, 2, 1, OdAccess::kReadWrite, false, 255},  {0x1600, 0, 1, OdAccess::kReadWrite, false, 1},
    {0x1600, 1, 4, OdAccess::kReadWrite, false, 0x60400010},
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  OdEntry entries[sizeof g_entries / sizeof g_entries[0]];
  for (std::size_t i = 0; i < sizeof entries / sizeof entries[0]; ++i) entries[i] = g_entries[i];
  OdTable od(entries, sizeof entries / sizeof entries[0]);
  PdoConfigGuard guard;
  od.set_hook(&guard);
  SdoServer server(od, kServerNode);
  SdoClient client;
  client.set_timeout_us(100000);
  FrameBuffer<4> out;
  SdoRequest current;
  bool finished_once = true;
  std::uint64_t now_us = 0;

  fuzz::RecordReader in(data, size);
  fuzz::Record r;
  while (in.next(r)) {
    const hal::CanFrame& f = r.frame;
    switch (r.op) {
      case 0:
      case 1: {  // a frame to the server
        out.clear();
        SdoFrame req;
        const bool to_server = decode_sdo_request(f, kServerNode, req);
        const bool handled = server.on_frame(f, out);
        SKID_FUZZ_CHECK(handled == to_server);
        if (handled) {
          SKID_FUZZ_CHECK(out.size() == (req.kind == SdoFrameKind::kAbort ? 0u : 1u));
          if (out.size() == 1) SKID_FUZZ_CHECK(out[0].id == 0x580u + kServerNode && out[0].dlc == 8);
        } else {
          SKID_FUZZ_CHECK(out.size() == 0);
        }
        break;
      }
      case 2: {  // start a transfer from the frame's bytes
        SdoRequest q;
        q.node = static_cast<std::uint8_t>(f.data[0] & 0x7Fu);
        q.index = static_cast<std::uint16_t>(f.data[1] | f.data[2] << 8);
        q.sub = f.data[3];
        q.direction = (f.data[4] & 1u) != 0 ? SdoDirection::kRead : SdoDirection::kWrite;
        q.size = static_cast<std::uint8_t>(f.data[4] >> 1 & 7u);
        q.value = static_cast<std::uint32_t>(f.data[5] | f.data[6] << 8 | f.data[7] << 16);
        out.clear();
        const bool was_busy = client.busy();
        if (client.start(q, now_us, out)) {
          SKID_FUZZ_CHECK(!was_busy && out.size() == 1 && out[0].id == 0x600u + q.node);
          current = q;
          finished_once = false;
        }
        break;
      }
      case 3: {  // time passes
        now_us += r.raw_id % 200000u;
        out.clear();
        client.process(now_us, out);
        break;
      }
      default: {  // a frame to the client
        out.clear();
        (void)client.on_frame(f, out);
        break;
      }
    }
    if (client.done() && !finished_once) {
      finished_once = true;
      const SdoResult& res = client.result();
      SKID_FUZZ_CHECK(res.request.node == current.node && res.request.index == current.index &&
                      res.request.sub == current.sub && res.request.direction == current.direction);
      if (res.ok() && current.direction == SdoDirection::kRead && current.size != 0 && res.size != 0)
        SKID_FUZZ_CHECK(res.size == current.size);
    }
  }
  return 0;
}
