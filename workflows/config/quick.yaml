# Coarse and short: the whole workflow in a few minutes on 2 cores (CI).
results: results-quick
# one thread per run, so that two runs share the 2 cores: 89 s for the whole workflow against 131 s
# with 2 threads per run (measured on an idle 2-core machine; OpenMP waits cost more than they
# save on runs of a few thousand particles)
threads: 1
studies:
  dambreak_kinematics:
    set: {dp: 0.0075, t_end: 0.4, snapshot_dt: 0.1, output_dt: 0.005}
    snapshot_times: [0.2, 0.4]
    variants:
      sph-dbc: {method: sph, set: {alpha: 0.1, wall: dbc}}
      sph-adami: {method: sph, set: {alpha: 0.1, wall: adami, collision_a: 0.8, collision_b: 0.2}}
      sph-adami-ld: {method: sph, set: {wall: adami, collision_a: 0.8, collision_b: 0.2, scheme: low_dissipation}}
      mps: {method: mps, set: {nu: 1.0e-6}}
      mps-wc: {method: mps, set: {nu: 1.0e-6, scheme: weakly_compressible}}
  viscosity_sweep:
    set: {dp: 0.01, t_end: 0.3, vtk: false, snapshot_dt: 0.1}
    sph: {alpha: [1.08e-3, 0.1]}
    mps: {nu: [1.0e-6, 1.0e-3], schemes: [standard, weakly_compressible]}
  hydrostatic:
    set: {dp: 0.04, t_end: 1.0, vtk: false, snapshot_dt: 0.5}
    variants:
      sph-adami-collision: {method: sph, set: {wall: adami, collision_a: 0.8, collision_b: 0.2}}
      sph-adami-collision-ld: {method: sph, set: {wall: adami, collision_a: 0.8, collision_b: 0.2, scheme: low_dissipation}}
      sph-dbc: {method: sph, set: {wall: dbc}}
      mps: {method: mps, set: {}}
      mps-wc: {method: mps, set: {scheme: weakly_compressible}}
  collision_sensitivity:
    set: {dp: 0.04, t_end: 1.0, vtk: false, snapshot_dt: 0.5, output_dt: 0.005}
    variants:
      case1: {method: sph, set: {wall: dbc}}
      case2: {method: sph, set: {wall: adami, collision_a: 0.80, collision_b: 0.20}}
      mps: {method: mps, set: {}}
      mps-wc: {method: mps, set: {scheme: weakly_compressible}}
  buchner_pressure:
    set: {dp: 0.04, t_end: 1.3, vtk: false, snapshot_dt: 0.5, max_density_deviation: 0.5}
    variants:
      sph-adami: {method: sph, set: {wall: adami, collision_a: 0.8, collision_b: 0.2, delta: 0.1, alpha: 0.05}}
      sph-adami-ld: {method: sph, set: {wall: adami, collision_a: 0.8, collision_b: 0.2, scheme: low_dissipation}}
      mps: {method: mps, set: {}}
      mps-wc: {method: mps, set: {scheme: weakly_compressible}}
  sloshing:
    set: {vtk: false, snapshot_dt: 0.5}
    variants:
      thesis-sph-adami: {case: sloshing, method: sph, set: {wall: adami, dp: 0.015, c0: 30, t_end: 2.6}}
      thesis-sph-adami-ld: {case: sloshing, method: sph, set: {wall: adami, dp: 0.015, c0: 30, t_end: 2.6, scheme: low_dissipation}}
      thesis-mps: {case: sloshing, method: mps, set: {dp: 0.015, t_end: 2.6}}
      thesis-mps-wc: {case: sloshing, method: mps, set: {dp: 0.015, t_end: 2.6, scheme: weakly_compressible}}
      faltinsen-sph-adami: {case: sloshing_faltinsen, method: sph, set: {wall: adami, dp: 0.04, t_end: 2.0}}
      faltinsen-sph-adami-ld: {case: sloshing_faltinsen, method: sph, set: {wall: adami, dp: 0.04, t_end: 2.0, scheme: low_dissipation}}
      faltinsen-mps: {case: sloshing_faltinsen, method: mps, set: {dp: 0.04, t_end: 2.0}}
      faltinsen-mps-wc: {case: sloshing_faltinsen, method: mps, set: {dp: 0.04, t_end: 2.0, scheme: weakly_compressible}}
      spheric10-sph-adami: {case: sloshing_spheric10, method: sph, set: {wall: adami, dp: 0.009, t_end: 2.6}}
  wavemaker:
    set: {vtk: false, snapshot_dt: 4.0, depth: 0.3, dp: 0.03, period: 1.5, wave_height: 0.03, flume_length: 3.0, t_end: 10.0, ramp_periods: 1, probes: "G1:1.2,0.3@eta;G2:1.8,0.3@eta"}
    variants:
      wall: {case: wavemaker, method: sph, set: {end: wall, c0: 17, alpha: 0.01}}
      damping: {case: wavemaker, method: sph, set: {end: damping, c0: 17, alpha: 0.01}}
      damping-ld: {case: wavemaker, method: sph, set: {end: damping, c0: 17, alpha: 0.0, scheme: low_dissipation}}
      # MPS's flumes (both schemes: tf-mps-*, tf-mps-wc-*, ciemito-mps*) are the full configuration's:
      # here they took 60 s (standard) and 105 s (weakly compressible) on one thread, more than the rest
  efficiency:
    bench: {sizes: [1], threads: [1, 2], repeats: 1, methods: [sph, mps]}
    accuracy:
      set: {t_end: 0.3, vtk: false, snapshot_dt: 0.1}
      dp: [0.015, 0.0075]
      methods: [sph, mps]
      schemes: {mps: [standard, weakly_compressible]}
  runtime_error:
    # the cheapest grid of every study: coarse, short, one thread a run (about 3 min of runs in all);
    # the points show the section works, not the front (the full configuration's grids do)
    set: {vtk: false}
    grids:
      dambreak: {case: dambreak, methods: [sph, mps], dp: [0.03, 0.015, 0.0075],
                 grid: {c0_factor: [5, 10, 20], mps.scheme: [standard, weakly_compressible]}}
      hydrostatic: {case: hydrostatic, methods: [sph, mps], dp: [0.05, 0.025],
                    set: {tank_length: 0.5, depth: 0.25, tank_height: 0.3, t_end: 0.5},
                    grid: {c0_factor: [10, 20], mps.dt_max: [0.002]}}
      buchner: {case: buchner, methods: [sph, mps], dp: [0.04],
                grid: {c0_factor: [20], mps.scheme: [standard, weakly_compressible]}}
      sloshing: {case: sloshing, methods: [sph, mps], dp: [0.02], set: {t_end: 6.0}, grid: {c0_factor: [20]}}
      faltinsen: {case: sloshing_faltinsen, methods: [sph, mps], dp: [0.04], set: {t_end: 6.0}}
      spheric10: {case: sloshing_spheric10, methods: [sph, mps], dp: [0.024], set: {t_end: 3.0},
                  grid: {c0_factor: [20]}}   # the first impact (2.37 s) only
      standing_wave: {case: standing_wave, methods: [sph, mps], dp: [0.04],
                      grid: {scheme: [thesis, low_dissipation]}}
      flume: {case: wavemaker, methods: [sph], dp: [0.04],
              set: {depth: 0.4, flume_length: 3.0, period: 1.2, wave_height: 0.04, ramp_periods: 1,
                    end: damping, damping_length: 1.2, t_end: 7.5, c0_factor: 20, probes: "G1:1.0,0.4@eta"},
              grid: {scheme: [thesis, low_dissipation]}}
  stability:
    # stress maps (pcbench stress): tiny dp and t_end, one thread a point; about 20 s in all
    set: {vtk: false}
    maps:
      dambreak-sph: {case: dambreak, method: sph, set: {dp: 0.02, t_end: 0.4},
                     grid: {cfl: [0.1, 0.25, 0.5], c0_factor: [5, 15, 50]}}
      hydrostatic-mps: {case: hydrostatic, method: mps,
                        set: {dp: 0.025, tank_length: 0.5, depth: 0.25, tank_height: 0.3, t_end: 1.0,
                              probes: "P_bottom:0.25,0@wall"},
                        grid: {dt_max: [5.0e-4, 1.0e-3, 2.0e-3], relaxation: [0.01, 0.1, 0.5]}}
      hydrostatic-mps-wc: {case: hydrostatic, method: mps,
                           set: {dp: 0.025, tank_length: 0.5, depth: 0.25, tank_height: 0.3, t_end: 1.0,
                                 probes: "P_bottom:0.25,0@wall", scheme: weakly_compressible},
                           grid: {cfl: [0.2, 0.8], eos_c0_factor: [5, 20]}}
