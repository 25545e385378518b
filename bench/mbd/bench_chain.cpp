// ForwardDynamics/<engine>/N and one RK4 step (StepRK4/scn/N, Step/mujoco/N) of an unbranched
// planar chain of N revolute links: 1 m, 1 kg, centre of mass at mid-link,
// inertia diag(1e-3, 1/12, 1/12) kg·m², gravity −z. Names compare one to one in JSON output.
// HybridDynamics/N (every other joint prescribed) against Aba/N: the same chain, the same
// state and external forces, kinematics included in both.
#include <scn/mbd/forces.hpp>
#include <scn/mbd/hybrid.hpp>
#include <scn/mbd/world.hpp>
#include <scn/solve/integrator.hpp>

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <scn/mbd/chain.hpp>

namespace {

constexpr int kSizes[] = {2, 10, 50, 200};

struct ScnChain {
  scn::mbd::World world;
  Eigen::VectorXd x, xdot, qdd;
  explicit ScnChain(int n) {
    world.add_multibody(scn::mbd::Model(scn::mbd::chain_spec(n)));
    world.add_force(std::make_unique<scn::mbd::Gravity>());
    x = world.initial_state();
    for (int i = 0; i < world.nv(); ++i) {
      x(i) = 0.1 * std::sin(i);
      x(world.nq() + i) = 0.2 * std::cos(i);
    }
    xdot = Eigen::VectorXd::Zero(world.nx());
    qdd = Eigen::VectorXd::Zero(world.nv());
  }
};

// MuJoCo model from an XML string. MJCF nests one <body> per link and MuJoCo's XML reader
// stops at depth ~100, so the chain is written as URDF (flat links and joints), which
// mj_loadXML also reads; a massless base link is welded to the world.
std::string mujoco_xml(int n) {
  std::ostringstream s;
  s << "<robot name='chain'><link name='base'/>";
  for (int i = 0; i < n; ++i) {
    s << "<link name='l" << i << "'><inertial><origin xyz='0.5 0 0'/><mass value='1'/>"
      << "<inertia ixx='0.001' iyy='0.0833333333333333' izz='0.0833333333333333' ixy='0' ixz='0' iyz='0'/>"
      << "</inertial></link>";
    s << "<joint name='j" << i << "' type='continuous'><parent link='" << (i == 0 ? std::string("base") : "l" + std::to_string(i - 1))
      << "'/><child link='l" << i << "'/><origin xyz='" << (i == 0 ? 0.0 : 1.0) << " 0 0'/><axis xyz='0 1 0'/></joint>";
  }
  s << "</robot>";
  return s.str();
}

struct MjChain {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  MjChain(int n, bool rk4) {
    const std::string xml = mujoco_xml(n);
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    if (mj_makeEmptyFileVFS(vfs.get(), "chain.urdf", static_cast<int>(xml.size())) != 0)
      throw std::runtime_error("mujoco VFS");
    const int idx = mj_findFileVFS(vfs.get(), "chain.urdf");
    std::memcpy(vfs->filedata[idx], xml.data(), xml.size());
    char err[1000] = {0};
    m = mj_loadXML("chain.urdf", vfs.get(), err, sizeof(err));
    mj_deleteVFS(vfs.get());
    if (!m) throw std::runtime_error(std::string("mujoco: ") + err);
    m->opt.timestep = 1e-3;
    m->opt.integrator = rk4 ? mjINT_RK4 : mjINT_EULER;
    m->opt.gravity[0] = 0.0;
    m->opt.gravity[1] = 0.0;
    m->opt.gravity[2] = -9.81;
    if (m->nv != n) throw std::runtime_error("mujoco: chain has " + std::to_string(m->nv) + " dofs");
    d = mj_makeData(m);
    for (int i = 0; i < m->nv; ++i) {
      d->qpos[i] = 0.1 * std::sin(i);
      d->qvel[i] = 0.2 * std::cos(i);
    }
  }
  ~MjChain() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
};

void forward_dynamics_scn(benchmark::State& st) {
  ScnChain c(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    c.world.accelerations(0.0, c.x, c.qdd);
    benchmark::DoNotOptimize(c.qdd.data());
    benchmark::ClobberMemory();
  }
}

void forward_dynamics_mujoco(benchmark::State& st) {
  MjChain c(static_cast<int>(st.range(0)), false);
  for (auto _ : st) {
    mj_forward(c.m, c.d);
    benchmark::DoNotOptimize(c.d->qacc);
    benchmark::ClobberMemory();
  }
}

void step_rk4_scn(benchmark::State& st) {
  ScnChain c(static_cast<int>(st.range(0)));
  scn::solve::WorldSystem sys(c.world);
  scn::solve::IntegratorOptions o;
  o.step = 1e-3;
  auto integ = scn::solve::make_integrator("rk4", sys, o);
  integ->reset(0.0, c.x);
  double t = 0.0;
  for (auto _ : st) {
    t += 1e-3;
    integ->advance(t);
    benchmark::DoNotOptimize(integ->state().data());
  }
}

void step_mujoco(benchmark::State& st) {
  MjChain c(static_cast<int>(st.range(0)), true);
  for (auto _ : st) {
    mj_step(c.m, c.d);
    benchmark::DoNotOptimize(c.d->qpos);
  }
}

struct AlgoChain {
  scn::mbd::Model m;
  scn::mbd::Data d;
  Eigen::VectorXd q, v, tau, qdd;
  std::vector<char> prescribed;
  explicit AlgoChain(int n)
      : m(scn::mbd::chain_spec(n)), d(m), q(n), v(n), tau(n), qdd(n), prescribed(static_cast<std::size_t>(n)) {
    for (int i = 0; i < n; ++i) {
      q(i) = 0.1 * std::sin(i);
      v(i) = 0.2 * std::cos(i);
      tau(i) = 0.3 * std::sin(2.0 * i);
      qdd(i) = 0.4 * std::cos(3.0 * i);
      prescribed[static_cast<std::size_t>(i)] = (i % 2 == 0) ? 1 : 0;
      d.fext[static_cast<std::size_t>(i)] << 0.0, 0.0, 0.0, 0.0, 0.0, -9.81;
    }
  }
};

void aba_chain(benchmark::State& st) {
  AlgoChain c(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    scn::mbd::aba(c.m, c.d, c.q, c.v, c.tau);
    benchmark::DoNotOptimize(c.d.qdd.data());
    benchmark::ClobberMemory();
  }
}

void hybrid_chain(benchmark::State& st) {
  AlgoChain c(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    scn::mbd::hybrid_dynamics(c.m, c.d, c.q, c.v, c.tau, c.qdd, c.prescribed.data());
    benchmark::DoNotOptimize(c.d.qdd.data());
    benchmark::DoNotOptimize(c.d.tau.data());
    benchmark::ClobberMemory();
  }
}

void hybrid_sizes(benchmark::internal::Benchmark* b) {
  for (int n : {10, 50, 200}) b->Arg(n);
  b->Unit(benchmark::kMicrosecond);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int n : kSizes) b->Arg(n);
  b->Unit(benchmark::kMicrosecond);
}

}  // namespace

BENCHMARK(forward_dynamics_scn)->Name("ForwardDynamics/scn")->Apply(sizes);
BENCHMARK(forward_dynamics_mujoco)->Name("ForwardDynamics/mujoco")->Apply(sizes);
BENCHMARK(step_rk4_scn)->Name("StepRK4/scn")->Apply(sizes);
BENCHMARK(step_mujoco)->Name("Step/mujoco")->Apply(sizes);

BENCHMARK(aba_chain)->Name("Aba")->Apply(hybrid_sizes);
BENCHMARK(hybrid_chain)->Name("HybridDynamics")->Apply(hybrid_sizes);
BENCHMARK_MAIN();
