// The flight path allocates nothing: Autopilot::Update() and the plant's RK4 step run without a
// single heap allocation once warmed up. Its own test binary, because it replaces the C
// allocator: malloc, calloc and realloc are wrapped with a counter and forwarded to glibc's own
// implementation (__libc_*), so every allocation is seen, whether it comes from operator new
// (libstdc++ calls malloc) or from Eigen's dynamic storage (Eigen calls malloc directly; a
// counting operator new alone would miss the per-channel Eigen::VectorXd this test guards
// against).
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdlib>

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "arclmi/controllers/arc_lmi/autopilot.hpp"
#include "arclmi/sim/plant_step.hpp"
#include "arclmi/vehicle/quadrotor_model.hpp"

extern "C" {
void* __libc_malloc(std::size_t size);  // NOLINT: glibc's implementation, exported
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void __libc_free(void* p);
}

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
void free(void* p) { __libc_free(p); }
}

namespace arclmi {
namespace {

long Allocations() { return g_allocations.load(std::memory_order_relaxed); }

// The counter itself works: both routes an allocation can take are seen.
TEST(AllocationCounter, SeesOperatorNewAndEigenDynamicStorage) {
  const long before = Allocations();
  int* volatile p = new int(3);
  delete p;
  EXPECT_GE(Allocations() - before, 1);
  const long mid = Allocations();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(7 + before % 2));
  EXPECT_EQ(v.sum(), 0.0);
  EXPECT_GE(Allocations() - mid, 1);
}

controllers::arc_lmi::Measurement FlightLikeMeasurement(double t, const vehicle::QuadrotorParams& model) {
  controllers::arc_lmi::Measurement m;
  const double s = std::sin(3.0 * t), c = std::cos(2.0 * t);
  m.t_s = t;
  m.p_N_m = {0.3 * s, -0.2 * c, -10.0 + 0.1 * s};
  m.v_N_mps = {0.2 * s, 0.1 * c, -0.05 * s};
  m.euler_rad = {0.05 * s, -0.04 * c, 0.3 * s};
  m.w_B_radps = {0.3 * c, 0.2 * s, -0.1 * c};
  m.omega_radps = vehicle::HoverRotorSpeeds(model) * (1.0 + 0.05 * s);
  return m;
}

TEST(NoAllocation, AutopilotUpdateAfterWarmUp) {
  const vehicle::QuadrotorParams model = vehicle::IrisTable31();
  for (auto type : {controllers::arc_lmi::ControllerType::kArcLmi, controllers::arc_lmi::ControllerType::kDirectAdaptive,
                    controllers::arc_lmi::ControllerType::kDeterministicRobust}) {
    controllers::arc_lmi::Autopilot ap =
        controllers::arc_lmi::Autopilot::Build(controllers::arc_lmi::DefaultAutopilotConfig(type), model);
    ASSERT_TRUE(ap.design().ok) << ap.design().reason;
    controllers::arc_lmi::Reference r;
    r.p_d_N_m = {0.5, -0.3, -10.2};
    r.psi_d_rad = 0.2;
    constexpr double kDt = 1e-3;
    double t = 0.0;
    for (int k = 0; k < 10; ++k, t += kDt) (void)ap.Update(FlightLikeMeasurement(t, model), r, kDt);

    double sink = 0.0;
    int valid = 0;
    const long before = Allocations();
    for (int k = 0; k < 1000; ++k, t += kDt) {
      const controllers::arc_lmi::Command cmd = ap.Update(FlightLikeMeasurement(t, model), r, kDt);
      sink += cmd.omega_cmd_radps.sum();
      valid += cmd.valid;
    }
    const long during = Allocations() - before;
    EXPECT_EQ(during, 0) << controllers::arc_lmi::ToString(type);
    EXPECT_EQ(valid, 1000) << controllers::arc_lmi::ToString(type);  // the steps did the real work
    EXPECT_TRUE(std::isfinite(sink));
  }
}

TEST(NoAllocation, PlantRk4Step) {
  const vehicle::QuadrotorParams model = vehicle::IrisTable31();
  vehicle::QuadrotorState s = vehicle::HoverState({0.0, 0.0, -10.0}, 0.3, model);
  const sim::PlantInput in{vehicle::HoverRotorSpeeds(model) * 1.01, Eigen::Vector3d(1.0, 0.5, 0.0)};
  s = sim::StepPlantRk4(s, 0.0, 1e-3, in, model);
  const long before = Allocations();
  for (int k = 1; k <= 1000; ++k) s = sim::StepPlantRk4(s, 1e-3 * k, 1e-3, in, model);
  EXPECT_EQ(Allocations() - before, 0);
  EXPECT_LT(s.p_N.z(), -10.0);  // 1 % more speed than hover: it climbed
}

}  // namespace
}  // namespace arclmi
