#include <omp.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <numeric>

#include "core/cell_list.hpp"
#include "core/kernels.hpp"
#include "core/solver.hpp"

namespace py = pybind11;
using namespace pcbench;

namespace {

template <class T>
py::array_t<T> by_id(const std::vector<T>& a, const std::vector<std::size_t>& order) {
  py::array_t<T> out(static_cast<py::ssize_t>(order.size()));
  auto o = out.template mutable_unchecked<1>();
  for (std::size_t k = 0; k < order.size(); ++k) o(k) = a[order[k]];
  return out;
}

/// Store index of every particle id, or -1 for a particle removed after leaving the domain.
std::vector<std::int64_t> index_by_id(const Solver& s) {
  const ParticleStore& st = s.store();
  std::vector<std::int64_t> at(s.num_created(), -1);
  for (std::size_t i = 0; i < st.size(); ++i) at[static_cast<std::size_t>(st.id[i])] = static_cast<std::int64_t>(i);
  return at;
}

/// A per-particle array in id order over every particle the case created: the store's value, or
/// `removed(id)` for a particle removed after leaving the domain.
template <class T, class R>
py::array_t<T> full_by_id(const std::vector<T>& a, const std::vector<std::int64_t>& at, R&& removed) {
  py::array_t<T> out(static_cast<py::ssize_t>(at.size()));
  auto o = out.template mutable_unchecked<1>();
  for (std::size_t k = 0; k < at.size(); ++k) o(k) = at[k] >= 0 ? a[static_cast<std::size_t>(at[k])] : removed(k);
  return out;
}

template <class K>
py::tuple eval_kernel(double h, py::array_t<double> r) {
  K k(h);
  auto rr = r.unchecked<1>();
  py::array_t<double> W(rr.shape(0)), F(rr.shape(0));
  auto w = W.mutable_unchecked<1>(); auto f = F.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < rr.shape(0); ++i) { w(i) = k.W(rr(i)); f(i) = rr(i) > 0 ? k.F(rr(i)) : 0.0; }
  return py::make_tuple(W, F);
}

}  // namespace

void register_core(py::module_& m) {
#ifdef PCBENCH_GIT_COMMIT
  m.attr("__git_commit__") = PCBENCH_GIT_COMMIT;  // source commit at configure time, or "unknown"
#else
  m.attr("__git_commit__") = "unknown";
#endif
  m.attr("KIND_OUT") = 3;  // kind of a removed particle in Solver.state() (store kinds: 0 fluid, 1 wall, 2 dummy)
  m.def("set_num_threads", [](int n) { omp_set_num_threads(n); }, "Set the OpenMP thread count.");
  // the threads a parallel region gets: the thread count, capped by OMP_THREAD_LIMIT where set
  m.def("get_max_threads", []() { return std::min(omp_get_max_threads(), omp_get_thread_limit()); });

  py::class_<Box>(m, "Box")
      .def(py::init([](double xmin, double xmax, double ymin, double ymax) { return Box{xmin, xmax, ymin, ymax}; }),
           py::arg("xmin"), py::arg("xmax"), py::arg("ymin"), py::arg("ymax"))
      .def_readwrite("xmin", &Box::xmin).def_readwrite("xmax", &Box::xmax)
      .def_readwrite("ymin", &Box::ymin).def_readwrite("ymax", &Box::ymax);

  py::class_<RigidKinematics>(m, "RigidKinematics", "Translation, rotation and their derivatives of a wall group")
      .def(py::init<>())
      .def_readonly("dx", &RigidKinematics::dx).def_readonly("dy", &RigidKinematics::dy)
      .def_readonly("theta", &RigidKinematics::theta)
      .def_readonly("vx", &RigidKinematics::vx).def_readonly("vy", &RigidKinematics::vy)
      .def_readonly("omega", &RigidKinematics::omega)
      .def_readonly("ax", &RigidKinematics::ax).def_readonly("ay", &RigidKinematics::ay)
      .def_readonly("alpha", &RigidKinematics::alpha);

  py::class_<HarmonicMotion>(m, "HarmonicMotion")
      .def(py::init<>())
      .def_readwrite("amp_x", &HarmonicMotion::amp_x).def_readwrite("amp_y", &HarmonicMotion::amp_y)
      .def_readwrite("amp_theta", &HarmonicMotion::amp_theta)
      .def_readwrite("omega", &HarmonicMotion::omega).def_readwrite("phase", &HarmonicMotion::phase)
      .def_readwrite("ramp_time", &HarmonicMotion::ramp_time);

  py::class_<TabulatedMotion>(m, "TabulatedMotion")
      .def(py::init<>())
      .def_readwrite("t", &TabulatedMotion::t).def_readwrite("cx", &TabulatedMotion::cx)
      .def_readwrite("cy", &TabulatedMotion::cy).def_readwrite("ctheta", &TabulatedMotion::ctheta);

  py::class_<WallMotion>(m, "WallMotion")
      .def(py::init<>())
      .def_readwrite("pivot_x", &WallMotion::pivot_x).def_readwrite("pivot_y", &WallMotion::pivot_y)
      .def_readwrite("harmonics", &WallMotion::harmonics).def_readwrite("tables", &WallMotion::tables)
      .def("moving", &WallMotion::moving)
      .def("at", &WallMotion::at, py::arg("t"), "Kinematics of the motion at time t.")
      .def("point", [](const WallMotion& w, double t, double xr, double yr) {
            const PointMotion pm = point_motion(w, w.at(t), xr, yr);
            return py::make_tuple(pm.x, pm.y, pm.vx, pm.vy, pm.ax, pm.ay);
          }, py::arg("t"), py::arg("x_ref"), py::arg("y_ref"),
          "(x, y, vx, vy, ax, ay) at time t of the material point at (x_ref, y_ref) at t = 0.");

  py::class_<StepModifier, std::shared_ptr<StepModifier>>(m, "StepModifier")
      .def_property_readonly("name", &StepModifier::name);
  py::class_<DampingZone, StepModifier, std::shared_ptr<DampingZone>>(m, "DampingZone")
      .def(py::init<double, double, double>(), py::arg("x_start"), py::arg("x_end"), py::arg("sigma_max"))
      .def_property_readonly("x_start", &DampingZone::x_start)
      .def_property_readonly("x_end", &DampingZone::x_end)
      .def_property_readonly("sigma_max", &DampingZone::sigma_max);

  py::class_<WallGroup>(m, "WallGroup")
      .def(py::init<>())
      .def_readwrite("name", &WallGroup::name).def_readwrite("motion", &WallGroup::motion)
      .def_readwrite("collision_a", &WallGroup::collision_a)
      .def_readwrite("collision_b", &WallGroup::collision_b)
      .def_readwrite("collision_rigid", &WallGroup::collision_rigid)
      .def_readwrite("tension", &WallGroup::tension);

  py::class_<StepStatus>(m, "StepStatus")
      .def_readonly("ok", &StepStatus::ok).def_readonly("reason", &StepStatus::reason)
      .def_readonly("particle", &StepStatus::particle).def_readonly("x", &StepStatus::x)
      .def_readonly("y", &StepStatus::y).def_readonly("value", &StepStatus::value)
      .def_readonly("t", &StepStatus::t).def_readonly("step", &StepStatus::step);

  py::class_<AdvanceResult>(m, "AdvanceResult")
      .def_readonly("steps", &AdvanceResult::steps).def_readonly("t", &AdvanceResult::t)
      .def_readonly("status", &AdvanceResult::status);

  py::class_<Solver>(m, "Solver")
      .def("set_particles", &Solver::set_particles, py::arg("x"), py::arg("y"), py::arg("vx"), py::arg("vy"),
           py::arg("rho"), py::arg("mass"), py::arg("kind"), py::arg("group"))
      .def("add_wall_group", &Solver::add_wall_group)
      .def("add_step_modifier", &Solver::add_step_modifier, py::arg("modifier"),
           "Append a zone that acts on the particles at the end of every step.")
      .def("fluid_fraction", &Solver::fluid_fraction, py::arg("px"), py::arg("py"), py::arg("h_factor"),
           "Kernel-summed fluid volume fraction at points (0.5 on the free surface).")
      .def("group_kinematics", &Solver::group_kinematics, py::arg("group"),
           "Kinematics of wall group `group` at the current time.")
      .def("wall_accelerations", [](const Solver& s) {
            const auto at = index_by_id(s);
            auto [ax, ay] = s.wall_acceleration_field();
            auto zero = [](std::size_t) { return 0.0; };
            return py::make_tuple(full_by_id(ax, at, zero), full_by_id(ay, at, zero));
          }, "Prescribed acceleration (ax, ay) of every particle as the Adami wall uses it, by particle id "
             "(zero for fluid and removed particles).")
      .def("wall_pair_forces", [](Solver& s) {
            auto [fx, fy] = s.wall_pair_forces();
            const auto at = index_by_id(s);
            auto zero = [](std::size_t) { return 0.0; };
            return py::make_tuple(full_by_id(fx, at, zero), full_by_id(fy, at, zero));
          }, "Force (fx, fy) per unit width the fluid exerts on each wall particle through the method's "
             "pair terms (SPH eq 23-24), by particle id (zero for fluid and removed particles).")
      .def_property_readonly("has_wall_pair_forces", &Solver::has_wall_pair_forces,
                             "Whether the method's pair forces balance pair by pair (SPH), so that "
                             "wall_pair_forces is the wall load.")
      .def("set_parts_out_max", &Solver::set_parts_out_max, py::arg("fraction"),
           "Remove fluid particles that leave the domain; stop when more than this share of the fluid left "
           "(0 = stop at the first).")
      .def_property_readonly("parts_out_max", &Solver::parts_out_max)
      .def_property_readonly("particles_out", [](const Solver& s) { return s.removed_particles().size(); },
                             "Fluid particles removed so far after leaving the domain or the density bounds.")
      .def_property_readonly("num_created", &Solver::num_created, "Particles the case created.")
      .def_property_readonly("num_fluid_created", &Solver::num_fluid_created)
      .def("removed_particles", [](const Solver& s) {
            const RemovedParticles& r = s.removed_particles();
            py::dict d;
            d["id"] = py::array_t<std::int64_t>(r.id.size(), r.id.data());
            d["x"] = py::array_t<double>(r.x.size(), r.x.data());
            d["y"] = py::array_t<double>(r.y.size(), r.y.data());
            d["vx"] = py::array_t<double>(r.vx.size(), r.vx.data());
            d["vy"] = py::array_t<double>(r.vy.size(), r.vy.data());
            d["rho"] = py::array_t<double>(r.rho.size(), r.rho.data());
            d["t"] = py::array_t<double>(r.t.size(), r.t.data());
            return d;
          }, "Removed fluid particles: id and position, velocity, density and time when they left the "
             "domain or the density bounds.")
      .def("advance", &Solver::advance, py::arg("t_target"), py::arg("max_steps"),
           py::call_guard<py::gil_scoped_release>())
      .def("interpolate_pressure", &Solver::interpolate_pressure)
      .def("step_diagnostics", &Solver::step_diagnostics, "Method-specific diagnostics of the last steps.")
      .def_property_readonly("time", &Solver::time)
      .def_property_readonly("step_count", &Solver::step_count)
      .def_property_readonly("last_dt", &Solver::last_dt)
      .def_property_readonly("collision_count", &Solver::collision_count)
      .def("collision_impulse", &Solver::collision_impulse, py::arg("group"),
           "Cumulative impulse (x, y) the collision model took from the fluid into wall group `group`.")
      .def("energy_budget", &Solver::energy_budget,
           "Cumulative change of the fluid's mechanical energy (J per unit width) by each end-of-step "
           "stage, by name, and 'wall_work', the work of moving walls on the fluid, since t = 0.")
      .def_property_readonly("num_particles", [](const Solver& s) { return s.store().size(); })
      .def("timers", [](Solver& s) { return s.timers().seconds; })
      .def("store_bytes", [](const Solver& s) { return s.store().heap_bytes(); },
           "Heap bytes of the particle store's arrays.")
      .def("heap_bytes", &Solver::heap_bytes,
           "Heap bytes the solver holds: store, neighbour search and the method's work arrays.")
      .def("reset_timers", [](Solver& s) { s.timers().clear(); })
      .def("checkpoint", [](const Solver& s) {
            py::dict d;
            for (const auto& [key, v] : s.checkpoint()) d[py::str(key)] = py::array_t<double>(v.size(), v.data());
            return d;
          }, "Complete solver state (store arrays in store order, t, dt, step, ...) as float64 arrays.")
      .def("restore", [](Solver& s, const py::dict& d) {
            Solver::StateMap state;
            for (const auto& [key, value] : d) {
              auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
              if (!a || a.ndim() > 1)
                throw std::invalid_argument("restore: '" + py::str(key).cast<std::string>() +
                                            "' is not a 1-d array of numbers");
              state[py::str(key).cast<std::string>()].assign(a.data(), a.data() + a.size());
            }
            s.restore(state);
          }, py::arg("state"), "Load a state from checkpoint() into a solver built from the same case.")
      .def("state", [](const Solver& s) {
            // arrays in particle-id order over every particle the case created (the store itself is
            // kept sorted by cell); a particle removed after leaving the domain keeps its state of
            // that moment with kind KIND_OUT and p = 0, so every array stays finite
            const ParticleStore& st = s.store();
            const RemovedParticles& r = s.removed_particles();
            const auto at = index_by_id(s);
            std::vector<std::size_t> out_index(at.size(), 0);  // id -> index in RemovedParticles
            for (std::size_t k = 0; k < r.size(); ++k) out_index[static_cast<std::size_t>(r.id[k])] = k;
            auto of = [&out_index](const std::vector<double>& v) {
              return [&out_index, values = &v](std::size_t id) { return (*values)[out_index[id]]; };
            };
            py::dict d;
            d["x"] = full_by_id(st.x, at, of(r.x));
            d["y"] = full_by_id(st.y, at, of(r.y));
            d["vx"] = full_by_id(st.vx, at, of(r.vx));
            d["vy"] = full_by_id(st.vy, at, of(r.vy));
            d["rho"] = full_by_id(st.rho, at, of(r.rho));
            d["p"] = full_by_id(st.p, at, [](std::size_t) { return 0.0; });
            d["mass"] = full_by_id(st.mass, at, of(r.mass));
            d["kind"] = full_by_id(st.kind, at, [](std::size_t) { return std::uint8_t{3}; });
            d["group"] = full_by_id(st.group, at, [](std::size_t) { return std::int32_t{-1}; });
            return d;
          }, "Particle arrays ordered by particle id (removed particles: kind KIND_OUT, their state when "
             "they left).");

  m.def("kernel_eval", [](const std::string& name, double h, py::array_t<double> r) {
        if (name == "wendland") return eval_kernel<kernels::Wendland>(h, r);
        if (name == "cubic") return eval_kernel<kernels::CubicSpline>(h, r);
        if (name == "quadratic") return eval_kernel<kernels::Quadratic>(h, r);
        if (name == "gaussian") return eval_kernel<kernels::Gaussian>(h, r);
        throw std::invalid_argument("unknown kernel '" + name + "'");
      }, py::arg("name"), py::arg("h"), py::arg("r"),
      "Evaluate W(r) and F(r) = (1/r) dW/dr of an SPH kernel (for tests and plots).");

  m.def("neighbour_pairs", [](std::vector<double> x, std::vector<double> y, double radius, const Box& box) {
        // all pairs i < j with |r_ij| < radius found by the cell list (original indices)
        ParticleStore s;
        const std::size_t n = x.size();
        s.x = std::move(x); s.y = std::move(y);
        for (auto* v : {&s.vx, &s.vy, &s.rho, &s.mass, &s.x_ref, &s.y_ref, &s.vx_old, &s.vy_old, &s.rho_old})
          v->assign(n, 0.0);
        s.kind.assign(n, FLUID); s.group.assign(n, -1);
        s.id.resize(n); std::iota(s.id.begin(), s.id.end(), 0);
        CellList cl(box, radius);
        cl.sort_and_build(s);
        std::vector<std::pair<std::int64_t, std::int64_t>> pairs;
        const double r2 = radius * radius;
        for (std::size_t i = 0; i < n; ++i) {
          cl.for_each_candidate(s.x[i], s.y[i], [&](std::size_t j) {
            if (j == i) return;
            const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j];
            if (dx * dx + dy * dy < r2 && s.id[i] < s.id[j]) pairs.emplace_back(s.id[i], s.id[j]);
          });
        }
        std::sort(pairs.begin(), pairs.end());
        return pairs;
      }, "Pairs (i, j), i < j, closer than radius, found by the cell-linked list.");
}
