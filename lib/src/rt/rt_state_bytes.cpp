#include "dutycycle/rt/rt_state_bytes.hpp"

#include <cstdint>
#include <cstring>
#include <type_traits>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"

namespace dutycycle {
namespace {

/// "dcRS" and a format number: bytes of another format are refused, never misread.
constexpr std::uint32_t magic = 0x53526364u;
constexpr std::uint32_t format_version = 3;  // 2: the sinkage field of model.md §14; 3: the shear stretch

/// Visits every field of the state in the one order both directions use.
template <class State, class Visitor>
void visit(State& s, Visitor&& f) {
  f(s.stream.started);
  f(s.stream.previous_t_s);
  f(s.stream.previous_u_m);
  for (auto* w : {&s.transient.right, &s.transient.left}) {
    f(w->jx), f(w->jy), f(w->field_lo), f(w->field_hi), f(w->stretch_lo_m), f(w->stretch_hi_m),
        f(w->wheel_speed_rad_per_s);
    f(w->jx_next), f(w->jy_next), f(w->bx), f(w->by), f(w->xx_jx), f(w->xx_jy), f(w->yy_jx), f(w->yy_jy);
    f(w->layer), f(w->layer_toward), f(w->layer_inner);
    f(w->cell_capacity), f(w->cell_moment), f(w->cell_axle), f(w->capacity_ratio), f(w->axle_ratio);
    f(w->col_capacity), f(w->col_axle), f(w->col_bulldozing), f(w->capacity_scratch);
    // The sinkage field (model.md §14): the memory's two fields, its re-map buffers, its maps,
    // counters and depth bound, the sinkage and its rate (Newton's start), the lattice's stresses
    // (empty on a rigid surface). The balance's workspace and the memory's caches are not state:
    // each balance refills them (the caches' stamp must not be read back, sinkage_memory.hpp).
    auto& z = w->sinkage;
    f(z.memory.depth_m), f(z.memory.inside_m), f(z.memory.next_depth), f(z.memory.next_inside);
    for (auto* map : {&z.memory.wheel_to_grid, &z.memory.last_trace})
      f(map->c), f(map->s), f(map->tx), f(map->ty);
    f(z.memory.remaps), f(z.memory.rotations), f(z.memory.depth_bound_m), f(z.sinkage_m),
        f(z.sinkage_rate_m_per_s), f(z.stress_Pa), f(z.modulus);
  }
  f(s.transient.started);
  f(s.transient.previous_t_s);
  f(s.transient.previous_u_m);
  f(s.transient.previous_gamma_R);
  f(s.transient.previous_gamma_L);
  auto& o = s.last;
  f(o.t_s), f(o.wheel_angle_deg), f(o.u_m), f(o.gamma_R_deg), f(o.gamma_L_deg), f(o.force_N), f(o.p_A_bar);
  f(o.p_B_bar), f(o.valve), f(o.v_m_per_s), f(o.status);
  f(s.last_integrated);
  f(s.last_t_s);
}

template <class T>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<std::vector<T>> : std::true_type {};

struct Writer {
  std::vector<unsigned char>& out;
  void raw(const void* p, std::size_t n) {
    // resize and copy, not insert: armel's g++ 12 reads vector::insert of a few bytes into an
    // empty vector as an overflow (-Wstringop-overflow, a known false positive) and -Werror stops
    const std::size_t at = out.size();
    out.resize(at + n);
    if (n != 0) std::memcpy(out.data() + at, p, n);
  }
  template <class T>
  void operator()(const T& value) {
    if constexpr (is_vector<T>::value) {
      const std::uint64_t n = value.size();
      raw(&n, sizeof n);
      raw(value.data(), value.size() * sizeof(typename T::value_type));
    } else if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, Valve>) {
      const auto byte = static_cast<std::uint8_t>(value);
      raw(&byte, 1);
    } else {
      static_assert(std::is_arithmetic_v<T>);
      raw(&value, sizeof value);
    }
  }
};

struct Reader {
  const unsigned char* p;
  std::size_t left;
  void raw(void* into, std::size_t n, const char* what) {
    if (n > left)
      throw Error(ExitCode::data, fmt::format("FMU state: {} bytes short of the {}", n - left, what));
    if (n == 0) return;  // an empty field: its data() may be null, which memcpy must not get
    std::memcpy(into, p, n);
    p += n;
    left -= n;
  }
  template <class T>
  void operator()(T& value) {
    if constexpr (is_vector<T>::value) {
      std::uint64_t n = 0;
      raw(&n, sizeof n, "size of a field");
      // The sizes are those of the target's own grids: a state of another preset or grid is
      // refused (and nothing is allocated).
      if (n != value.size())
        throw Error(
            ExitCode::data,
            fmt::format("FMU state: a field of {} values where this unit's has {} (another preset or grid)",
                        n, value.size()));
      raw(value.data(), value.size() * sizeof(typename T::value_type), "field values");
    } else if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, Valve>) {
      // Not every byte is a bool or a Valve: read the number and check it.
      std::uint8_t byte = 0;
      raw(&byte, 1, "fields");
      if (byte > (std::is_same_v<T, bool> ? 1 : 2))
        throw Error(ExitCode::data, fmt::format("FMU state: {} where a flag or a valve is expected", byte));
      value = static_cast<T>(byte);
    } else {
      raw(&value, sizeof value, "fields");
    }
  }
};

}  // namespace

std::vector<unsigned char> rt_state_bytes(const RtStepState& state) {
  std::vector<unsigned char> out;
  Writer w{out};
  w(magic);
  w(format_version);
  visit(state, w);
  return out;
}

void rt_state_from_bytes(const unsigned char* bytes, std::size_t size, RtStepState& into) {
  RtStepState read = into;  // sizes of the target; `into` is left alone on any error
  Reader r{bytes, size};
  std::uint32_t m = 0, version = 0;
  r(m);
  r(version);
  if (m != magic || version != format_version)
    throw Error(ExitCode::data, fmt::format("FMU state: not a dutycycle state of format {}", format_version));
  visit(read, r);
  if (r.left != 0) throw Error(ExitCode::data, fmt::format("FMU state: {} bytes beyond the state", r.left));
  into = read;
}

}  // namespace dutycycle
