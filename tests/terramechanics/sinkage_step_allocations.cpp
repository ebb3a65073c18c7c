// step_sinkage allocates nothing (model.md §14: the sinkage field's step is allocation-free, as
// the real-time step it runs in, model.md §12): every operator new of the process goes through
// the counter below, which must stay 0 over the steps of a pivot about the contact centre (long
// enough for the grid to turn: a bilinear re-map), a locked pivot about a point 0.30 m aside, a
// roll at 2 m/s (whole-cell shifts), a sample at rest, an unloading and a reloading, at 1 ms and
// 5 ms (sub-steps), on fertile loam and moist heavy clay. A separate program, because it replaces
// the global allocation functions.
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/terramechanics/contact.hpp"
#include "dutycycle/terramechanics/transient/wheel_sinkage.hpp"

namespace {
bool counting = false;
unsigned long allocations = 0;

void* allocate(std::size_t size) {
  if (counting) ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* allocate_aligned(std::size_t size, std::align_val_t alignment) {
  if (counting) ++allocations;
  const std::size_t a = std::size_t(alignment);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, std::align_val_t a) { return allocate_aligned(size, a); }
void* operator new[](std::size_t size, std::align_val_t a) { return allocate_aligned(size, a); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (counting) ++allocations;
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  if (counting) ++allocations;
  return std::malloc(size ? size : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

int main() {
  using namespace dutycycle;
  const std::string data = DUTYCYCLE_TEST_DATA_DIR;
  const Tractor tractor = load_tractor(data + "/tractors/t6-180.json");
  const double W = tractor.front_axle_load_N, rate = 5.0 * 3.14159265358979323846 / 180.0;
  int failed = 0, shifts = 0, bilinear = 0;
  for (const char* soil_id : {"fertile-loam", "moist-heavy-clay"}) {
    const Soil soil = load_soil(data + "/soils/" + soil_id + ".json");
    const ContactSolution contact = solve_contact(soil, tractor.tyre, {W, std::nullopt});
    SinkageFieldOptions options;
    options.unloading_modulus_Pa_per_m = 2e8;
    const WheelSinkageModel model = make_wheel_sinkage_model(soil, tractor.tyre, contact, options);
    WheelSinkageState state = make_wheel_sinkage_state(model);
    allocations = 0;
    counting = true;  // the construction allocated; count from here
    const struct {
      SoilMotion motion;
      double load, dt;
      int samples;
    } phases[] = {{{}, W, 0.0, 1},
                  {{0.0, 0.0, 4 * rate}, W, 0.005, 1000},  // 100° about C: the grid turns
                  {{rate * -0.30, 0.0, rate}, W, 0.001, 2000},
                  {{2.0, 0.0, 0.0}, W, 0.001, 500},  // 1 m: whole-cell shifts
                  {{2.0, 0.1, 0.2}, W, 0.005, 100},
                  {{}, 0.5 * W, 0.01, 3},
                  {{}, W, 0.01, 3}};
    for (const auto& phase : phases)
      for (int i = 0; i < phase.samples; ++i) step_sinkage(model, state, phase.motion, phase.load, phase.dt);
    counting = false;
    const int remaps = state.memory.remaps, rotations = state.memory.rotations;
    shifts += remaps - rotations, bilinear += rotations;
    failed += allocations != 0;
    std::printf("%s %lu allocations over the steps on %s (%d re-maps, %d of them bilinear)\n",
                allocations == 0 ? "ok" : "FAIL", allocations, soil_id, remaps, rotations);
  }
  // The runs must have passed both kinds of re-map, or they prove nothing about them (on the clay's
  // longer footprint the turning grid no longer covers it: a bilinear re-map).
  if (shifts == 0 || bilinear == 0) {
    std::printf("FAIL the runs passed %d whole-cell shifts and %d bilinear re-maps: expected both\n", shifts,
                bilinear);
    ++failed;
  }
  return failed ? 1 : 0;
}
