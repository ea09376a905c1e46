#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "mps/mps.hpp"

namespace py = pybind11;
using namespace pcbench;

void register_mps(py::module_& m) {
  py::enum_<PPEPreconditioner>(m, "PPEPreconditioner")
      .value("ic", PPEPreconditioner::IncompleteCholesky)
      .value("jacobi", PPEPreconditioner::Jacobi);

  py::enum_<PressureGradient>(m, "PressureGradient")
      .value("pmin", PressureGradient::PMin)
      .value("cmps", PressureGradient::CMPS);

  py::enum_<PPEDivergence>(m, "PPEDivergence")
      .value("eq9", PPEDivergence::Eq9)
      .value("hs", PPEDivergence::HS);

  py::enum_<LaplacianModel>(m, "LaplacianModel")
      .value("eq10", LaplacianModel::Eq10)
      .value("hl", LaplacianModel::HL);

  py::enum_<MPSPressure>(m, "MPSPressure")
      .value("ppe", MPSPressure::PPE)
      .value("eos", MPSPressure::EOS);

  py::class_<MPSParams>(m, "MPSParams")
      .def(py::init<>())
      .def_readwrite("dp", &MPSParams::dp).def_readwrite("rho0", &MPSParams::rho0)
      .def_readwrite("gx", &MPSParams::gx).def_readwrite("gy", &MPSParams::gy)
      .def_readwrite("nu", &MPSParams::nu)
      .def_readwrite("re_n", &MPSParams::re_n).def_readwrite("re_lap", &MPSParams::re_lap)
      .def_readwrite("relaxation", &MPSParams::relaxation)
      .def_readwrite("compressibility", &MPSParams::compressibility)
      .def_readwrite("divergence", &MPSParams::divergence)
      .def_readwrite("ecs", &MPSParams::ecs)
      .def_readwrite("laplacian", &MPSParams::laplacian)
      .def_readwrite("shifting", &MPSParams::shifting)
      .def_readwrite("ds_distance", &MPSParams::ds_distance)
      .def_readwrite("ds_relaxation", &MPSParams::ds_relaxation)
      .def_readwrite("beta1", &MPSParams::beta1).def_readwrite("beta2", &MPSParams::beta2)
      .def_readwrite("surface_both", &MPSParams::surface_both)
      .def_readwrite("ppe_tol", &MPSParams::ppe_tol).def_readwrite("ppe_max_iter", &MPSParams::ppe_max_iter)
      .def_readwrite("preconditioner", &MPSParams::preconditioner)
      .def_readwrite("gradient", &MPSParams::gradient)
      .def_readwrite("gradient_correction", &MPSParams::gradient_correction)
      .def_readwrite("gradient_dry_walls", &MPSParams::gradient_dry_walls)
      .def_readwrite("clip_negative_pressure", &MPSParams::clip_negative_pressure)
      .def_readwrite("surface_extrapolation", &MPSParams::surface_extrapolation)
      .def_readwrite("dummy_hydrostatic", &MPSParams::dummy_hydrostatic)
      .def_readwrite("cfl", &MPSParams::cfl).def_readwrite("dt_max", &MPSParams::dt_max)
      .def_readwrite("pressure", &MPSParams::pressure)
      .def_readwrite("eos_c0", &MPSParams::eos_c0)
      .def_readwrite("eos_delta", &MPSParams::eos_delta)
      .def_readwrite("eos_alpha", &MPSParams::eos_alpha)
      .def_readwrite("max_density_deviation", &MPSParams::max_density_deviation)
      .def_readwrite("collision_a", &MPSParams::collision_a)
      .def_readwrite("collision_b", &MPSParams::collision_b)
      .def_readwrite("domain", &MPSParams::domain);

  m.def("make_mps", &make_mps, py::arg("params"), py::arg("weight"),
        "Create an MPS solver; the weight (sextic, koshizuka, gaussian) picks a compiled instance.");

  m.def("mps_laplacian", &mps::laplacian, py::arg("x"), py::arg("y"), py::arg("phi"), py::arg("re"),
        py::arg("dp"), py::arg("weight"), py::arg("model") = "eq10",
        "MPS Laplacian of phi at every particle: eq10 (n0, lambda0 from the square lattice of dp) or hl "
        "(Khayyer & Gotoh 2010, normalised on the lattice).");
  m.def("mps_divergence", &mps::divergence, py::arg("x"), py::arg("y"), py::arg("ux"), py::arg("uy"), py::arg("re"),
        py::arg("dp"), py::arg("weight"), py::arg("model") = "eq9",
        "MPS divergence of (ux, uy) at every particle: eq9 or hs (-(1/n0) Dn/Dt, Khayyer & Gotoh 2009).");
  m.def("mps_gradient", &mps::gradient, py::arg("x"), py::arg("y"), py::arg("phi"), py::arg("re"),
        py::arg("dp"), py::arg("weight"), py::arg("corrected") = false,
        "MPS gradient (eq 8, no P_min correction): (gx, gy); corrected: times the corrective matrix "
        "(Khayyer & Gotoh 2011).");
  m.def("mps_lattice_constants", &mps::lattice_constants, py::arg("re"), py::arg("dp"), py::arg("weight"),
        "(n0, lambda0, N0) of a fully supported particle of the square lattice (eq 11-12).");
}
