// dutycycle-rt's datagram decoder and the step behind it: any bytes decode without a crash;
// what decodes as answerable steps the model; the outputs are finite, the inactive valve is
// 0 bar, an input error is the fail-safe, and a decoded request encodes back to its bytes.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "dutycycle/rt/datagram.hpp"
#include "dutycycle/rt/rt_status.hpp"
#include "dutycycle/rt/rt_step.hpp"
#include "fuzz_support.hpp"

namespace {
dutycycle::RtStep& step() {
  static const std::unique_ptr<dutycycle::RtStep> s = [] {
    dutycycle::DutyCycleRequest r;
    r.soil = std::string(DUTYCYCLE_FUZZ_DATA_DIR) + "/soils/fertile-loam.json";
    r.tractor = std::string(DUTYCYCLE_FUZZ_DATA_DIR) + "/tractors/t4-75-4rm.json";
    r.bench = std::string(DUTYCYCLE_FUZZ_DATA_DIR) + "/share/bench/paper-platform.json";
    return std::make_unique<dutycycle::RtStep>(r);
  }();
  return *s;
}
}  // namespace

DUTYCYCLE_FUZZ_TARGET(rt_datagram) {
  using namespace dutycycle;
  RequestDatagram request;
  const RequestCheck check = decode_request({data, size}, request);
  if (check == RequestCheck::ok) {
    std::uint8_t again[request_datagram_size];
    encode_request(request, again);
    if (std::memcmp(again, data, size) != 0) std::abort();  // decode and encode disagree
    const RtInput in{request.t_s, request.input,
                     (request.flags & request_flag_rod_position) ? RtInputKind::rod_position_m
                                                                 : RtInputKind::wheel_angle_deg,
                     request.v_m_per_s};
    const RtOutput out = step().step(in);
    if (!std::isfinite(out.force_N) || !std::isfinite(out.p_A_bar) || !std::isfinite(out.p_B_bar))
      std::abort();
    if (out.p_A_bar < 0 || out.p_B_bar < 0 || (out.p_A_bar > 0 && out.p_B_bar > 0)) std::abort();
    if ((out.status & rt_status::input_error) && (out.force_N != 0 || out.p_A_bar != 0 || out.p_B_bar != 0))
      std::abort();
    if (((out.status & rt_status::input_error) != 0) == step().accepts(in)) std::abort();  // must agree
    ReplyDatagram reply;
    reply.status = static_cast<std::uint16_t>(out.status);
    reply.force_N = out.force_N;
    std::uint8_t bytes[reply_datagram_size];
    encode_reply(reply, bytes);
    ReplyDatagram back;
    if (!decode_reply(bytes, back) || back.status != reply.status || back.force_N != reply.force_N)
      std::abort();
  } else if (size == request_datagram_size && check == RequestCheck::wrong_size) {
    std::abort();  // a 40-byte datagram is never rejected for its size
  }
  return 0;
}
