// No heap allocation inside a dynamics evaluation or an integrator step.
//
// This executable replaces the global operator new/delete and (outside AddressSanitizer
// builds, whose runtime owns malloc) the C allocation functions with counting versions that
// forward to glibc's __libc_* entry points, so Eigen's aligned_malloc is counted as well.
// Each test warms up once (first-touch sizing), then counts allocations around the call.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "solve_support.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
inline void count() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
#define SCN_COUNT_MALLOC 0
#else
#define SCN_COUNT_MALLOC 1
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) noexcept {
  count();
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) noexcept {
  count();
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) noexcept {
  count();
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t al, std::size_t n) noexcept {
  count();
  return __libc_memalign(al, n);
}
void* memalign(std::size_t al, std::size_t n) noexcept {
  count();
  return __libc_memalign(al, n);
}
int posix_memalign(void** out, std::size_t al, std::size_t n) noexcept {
  count();
  *out = __libc_memalign(al, n);
  return *out ? 0 : 12;  // ENOMEM
}
void free(void* p) noexcept { __libc_free(p); }
}
#endif

void* operator new(std::size_t n) {
  count();
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  count();
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, std::align_val_t al) {
  count();
  void* p = nullptr;
  if (posix_memalign(&p, static_cast<std::size_t>(al), n ? n : 1) == 0) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t al) { return operator new(n, al); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace scn;
using namespace scn::test;
using Eigen::VectorXd;

namespace {

template <class F>
long allocations_in(F&& f) {
  f();  // warm-up
  g_allocations = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_allocations.load();
}

// A crane-like world: a 6-link chain, a floating block on a wire, mixed joints in a random tree.
struct Scene {
  World world;
  std::unique_ptr<solve::WorldSystem> sys;
  VectorXd x, xdot, qdd;
  Scene() {
    world.add_multibody(Model(chain_spec(6, "crane")));
    MultibodySpec block;
    block.name = "block";
    BodySpec b;
    b.name = "block";
    b.mass = 100.0;
    b.inertia = Vec3(10.0, 20.0, 25.0).asDiagonal();
    block.bodies.push_back(b);
    JointSpec j;
    j.name = "float";
    j.type = JointType::free;
    j.parent = "world";
    j.child = "block";
    block.joints.push_back(j);
    world.add_multibody(Model(block));
    std::mt19937 rng(5);
    world.add_multibody(Model(random_tree(8, rng)));
    world.add_force(std::make_unique<Gravity>());
    Wire::Params p;
    p.EA = 1e5;
    p.parts = 2;
    p.L0 = 7.0;
    p.damping = 0.01;
    world.add_force(std::make_unique<Wire>("W1", world, world.body("crane", "link5"), Vec3(1, 0, 0),
                                           world.body("block", "block"), Vec3::Zero(), p));
    sys = std::make_unique<solve::WorldSystem>(world);
    x = world.initial_state();
    x(world.q_offset(1) + 2) = -4.0;
    xdot = VectorXd::Zero(world.nx());
    qdd = VectorXd::Zero(world.nv());
    world.normalize(x);
  }
};

}  // namespace

TEST(NoAllocation, CountingWorks) {
  const long n = allocations_in([] {
    auto* p = new int(3);
    delete p;
  });
  EXPECT_GE(n, 1);
#if SCN_COUNT_MALLOC
  const long m = allocations_in([] { Eigen::VectorXd v = Eigen::VectorXd::Zero(100); (void)v; });
  EXPECT_GE(m, 1) << "Eigen heap allocations must be visible to the counter";
#endif
}

TEST(NoAllocation, AbaRneaCrbaOnMixedTree) {
  std::mt19937 rng(9);
  const Model m(random_tree(12, rng));
  Data d(m);
  VectorXd q, v;
  random_state(m, rng, q, v);
  const VectorXd tau = VectorXd::Random(m.nv());
  EXPECT_EQ(allocations_in([&] { aba(m, d, q, v, tau); }), 0);
  EXPECT_EQ(allocations_in([&] { rnea(m, d, q, v, tau); }), 0);
  EXPECT_EQ(allocations_in([&] { crba(m, d, q); }), 0);
}

TEST(NoAllocation, WorldEvaluation) {
  Scene s;
  EXPECT_EQ(allocations_in([&] { s.world.accelerations(0.0, s.x, s.qdd); }), 0);
  EXPECT_EQ(allocations_in([&] { s.world.rhs(0.0, s.x, s.xdot); }), 0);
}

TEST(NoAllocation, IntegratorSteps) {
  for (const char* method : {"rk4", "euler", "semi_implicit_euler", "ab4", "hht"}) {
    Scene s;
    auto integ = make(method, *s.sys, 1e-3);
    integ->reset(0.0, s.x);
    const int iq = s.world.q_offset(0);
    integ->set_events({{"J0 reaches 80 deg", [iq](double, solve::ConstVecRef x) { return x(iq) - 1.4; },
                        solve::Direction::rising}});
    for (int k = 0; k < 5; ++k) integ->advance((k + 1) * 1e-3);  // past any multistep start-up
    double t = 5e-3;
    EXPECT_EQ(allocations_in([&] {
                t += 1e-3;
                integ->advance(t);
              }),
              0)
        << method;
  }
}
