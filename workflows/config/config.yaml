# Full thesis resolutions. Quick (CI) settings: config/quick.yaml.
results: results
threads: 2
studies:
  dambreak_kinematics:
    # thesis 3.1 / 4.2: front vs Martin & Moyce and Koshizuka & Oka, snapshots at 0.2/0.4/0.8 s, gap
    set: {dp: 0.00375, t_end: 0.8, snapshot_dt: 0.1, output_dt: 0.005}
    snapshot_times: [0.2, 0.4, 0.8]
    variants:
      sph-dbc: {method: sph, set: {alpha: 0.1, wall: dbc}}
      sph-adami: {method: sph, set: {alpha: 0.1, wall: adami, collision_a: 0.8, collision_b: 0.2}}
      sph-adami-ld: {method: sph, set: {wall: adami, collision_a: 0.8, collision_b: 0.2, scheme: low_dissipation}}
      mps: {method: mps, set: {nu: 1.0e-6}}
      mps-wc: {method: mps, set: {nu: 1.0e-6, scheme: weakly_compressible}}
  viscosity_sweep:
    # thesis Table 2 / Fig. 15
    set: {dp: 0.00375, t_end: 0.3, vtk: false, snapshot_dt: 0.1}
    sph: {alpha: [1.08e-5, 1.08e-3, 1.08e-1, 0.3, 0.538]}
    mps: {nu: [1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2], schemes: [standard, weakly_compressible]}
  hydrostatic:
    # thesis 4.1, Fig. 24-26: mid-bottom wall pressure vs rho g h
    set: {dp: 0.01, t_end: 2.0, vtk: false, snapshot_dt: 0.5}
    variants:
      sph-adami-collision: {method: sph, set: {wall: adami, collision_a: 0.8, collision_b: 0.2}}
      sph-adami-collision-ld: {method: sph, set: {wall: adami, collision_a: 0.8, collision_b: 0.2, scheme: low_dissipation}}
      sph-adami: {method: sph, set: {wall: adami}}
      sph-dbc: {method: sph, set: {wall: dbc}}
      mps: {method: mps, set: {}}
      mps-wc: {method: mps, set: {scheme: weakly_compressible}}
  collision_sensitivity:
    # thesis Table 3, Fig. 32 (dam-break pressure set-up: L = 0.4 m, 3200 particles)
    set: {dp: 0.01, t_end: 3.0, vtk: false, snapshot_dt: 0.5, output_dt: 0.002}
    variants:
      case1: {method: sph, set: {wall: dbc}}
      case2: {method: sph, set: {wall: adami, collision_a: 0.80, collision_b: 0.20}}
      case3: {method: sph, set: {wall: adami, collision_a: 0.80, collision_b: 0.35}}
      case4: {method: sph, set: {wall: adami, collision_a: 0.92, collision_b: 0.20}}
      case5: {method: sph, set: {wall: adami, collision_a: 0.92, collision_b: 0.35}}
      # MPS: the thesis' collision model (0.97, 0.2) on every pair, a higher restitution, and the
      # weakly-compressible scheme with the model against walls only (0.8, 0.2)
      mps: {method: mps, set: {}}
      mps-b0.35: {method: mps, set: {collision_b: 0.35}}
      mps-wc: {method: mps, set: {scheme: weakly_compressible}}
  buchner_pressure:
    # Buchner (2002) P1 on the downstream wall, and the run-up's wall load against the control-volume
    # momentum balance for SPH-Adami, SPH-DBC and MPS at three resolutions (convergence in dp)
    set: {dp: 0.01, t_end: 1.85, vtk: false, snapshot_dt: 0.25, max_density_deviation: 0.5}
    variants:
      sph-adami: {method: sph, set: {wall: adami, collision_a: 0.8, collision_b: 0.2, delta: 0.1, alpha: 0.05}}
      sph-adami-ld: {method: sph, set: {wall: adami, collision_a: 0.8, collision_b: 0.2, scheme: low_dissipation}}
      sph-adami-dp0.02: {method: sph, set: {dp: 0.02, wall: adami, collision_a: 0.8, collision_b: 0.2, delta: 0.1, alpha: 0.05}}
      sph-adami-dp0.005: {method: sph, set: {dp: 0.005, wall: adami, collision_a: 0.8, collision_b: 0.2, delta: 0.1, alpha: 0.05}}
      sph-dbc: {method: sph, set: {wall: dbc, delta: 0.1, alpha: 0.05}}
      sph-dbc-dp0.02: {method: sph, set: {dp: 0.02, wall: dbc, delta: 0.1, alpha: 0.05}}
      sph-dbc-dp0.005: {method: sph, set: {dp: 0.005, wall: dbc, delta: 0.1, alpha: 0.05}}
      mps: {method: mps, set: {}}
      mps-dp0.02: {method: mps, set: {dp: 0.02}}
      mps-dp0.005: {method: mps, set: {dp: 0.005}}
      # half the time step at dp 0.01 (dp 0.005's step): the MPS wall load's dependence on dt
      mps-cfl0.1: {method: mps, set: {cfl: 0.1}}
      mps-wc: {method: mps, set: {scheme: weakly_compressible}}
      mps-wc-dp0.02: {method: mps, set: {dp: 0.02, scheme: weakly_compressible}}
      mps-wc-dp0.005: {method: mps, set: {dp: 0.005, scheme: weakly_compressible}}
  sloshing:
    # thesis 3.2 / 4.3 (P on the left wall at the still level, moving with the tank), Faltinsen et al.
    # (2000) elevation gauge, SPHERIC Test 10 sensor 1; SPH-DBC, SPH-Adami + collision, MPS
    set: {vtk: true}
    variants:
      thesis-sph-adami: {case: sloshing, method: sph, set: {wall: adami}}
      thesis-sph-adami-ld: {case: sloshing, method: sph, set: {wall: adami, scheme: low_dissipation}}
      thesis-sph-dbc: {case: sloshing, method: sph, set: {wall: dbc, collision_a: 0}}
      thesis-mps: {case: sloshing, method: mps, set: {}}
      thesis-mps-wc: {case: sloshing, method: mps, set: {scheme: weakly_compressible}}
      faltinsen-sph-adami: {case: sloshing_faltinsen, method: sph, set: {wall: adami, vtk: false}}
      faltinsen-sph-adami-ld: {case: sloshing_faltinsen, method: sph, set: {wall: adami, vtk: false, scheme: low_dissipation}}
      faltinsen-sph-dbc: {case: sloshing_faltinsen, method: sph, set: {wall: dbc, collision_a: 0, vtk: false}}
      faltinsen-mps: {case: sloshing_faltinsen, method: mps, set: {vtk: false}}
      faltinsen-mps-wc: {case: sloshing_faltinsen, method: mps, set: {vtk: false, scheme: weakly_compressible}}
      spheric10-sph-adami: {case: sloshing_spheric10, method: sph, set: {wall: adami, vtk: false}}
      spheric10-sph-adami-ld: {case: sloshing_spheric10, method: sph, set: {wall: adami, vtk: false, scheme: low_dissipation}}
      spheric10-sph-dbc: {case: sloshing_spheric10, method: sph, set: {wall: dbc, collision_a: 0, vtk: false}}
      spheric10-mps: {case: sloshing_spheric10, method: mps, set: {vtk: false}}
      spheric10-mps-wc: {case: sloshing_spheric10, method: mps, set: {vtk: false, scheme: weakly_compressible}}
  wavemaker:
    # thesis 4.4 / Table 4-5 (h 1 m, dp 0.02, T 1 s, S 0.16 m, c0 150, 60 s): wall, sponge, damping zone;
    # transfer function in the linear regime (h 0.3 m, H/L ~ 0.01) over kh; CIEMito against the experiment
    set: {vtk: false, snapshot_dt: 5.0}
    variants:
      thesis-wall: {case: wavemaker, method: sph, set: {end: wall}}
      thesis-sponge: {case: wavemaker, method: sph, set: {end: sponge}}
      thesis-damping: {case: wavemaker, method: sph, set: {end: damping}}
      thesis-damping-ld: {case: wavemaker, method: sph, set: {end: damping, scheme: low_dissipation}}
      # the thesis' kernel (h = sqrt(2) dp, Table 1) beside the flume default h = 2 dp
      thesis-damping-kernel1.41: {case: wavemaker, method: sph, set: {end: damping, h_factor: 1.4142135623730951, wall_layers: 3}}
      tf-T1.0: {case: wavemaker, method: sph, set: {depth: 0.3, dp: 0.01, c0: 17, alpha: 0.01, period: 1.0, wave_height: 0.015, end: damping, flume_length: 5.0, t_end: 15, probes: "G1:1.2,0.3@eta;G2:1.5,0.3@eta"}}
      tf-T1.5: {case: wavemaker, method: sph, set: {depth: 0.3, dp: 0.01, c0: 17, alpha: 0.01, period: 1.5, wave_height: 0.02, end: damping, flume_length: 6.0, t_end: 18, probes: "G1:1.2,0.3@eta;G2:1.8,0.3@eta"}}
      tf-T2.0: {case: wavemaker, method: sph, set: {depth: 0.3, dp: 0.01, c0: 17, alpha: 0.01, period: 2.0, wave_height: 0.02, end: damping, flume_length: 7.0, t_end: 22, probes: "G1:1.2,0.3@eta;G2:2.0,0.3@eta"}}
      tf-T3.0: {case: wavemaker, method: sph, set: {depth: 0.3, dp: 0.01, c0: 17, alpha: 0.01, period: 3.0, wave_height: 0.02, end: damping, flume_length: 9.0, t_end: 30, probes: "G1:1.2,0.3@eta;G2:2.4,0.3@eta"}}
      tf-mps-T1.0: {case: wavemaker, method: mps, set: {depth: 0.3, dp: 0.01, period: 1.0, wave_height: 0.015, end: damping, flume_length: 5.0, t_end: 15, probes: "G1:1.2,0.3@eta;G2:1.5,0.3@eta"}}
      tf-mps-wc-T1.0: {case: wavemaker, method: mps, set: {depth: 0.3, dp: 0.01, period: 1.0, wave_height: 0.015, end: damping, flume_length: 5.0, t_end: 15, probes: "G1:1.2,0.3@eta;G2:1.5,0.3@eta", scheme: weakly_compressible}}
      tf-mps-T1.5: {case: wavemaker, method: mps, set: {depth: 0.3, dp: 0.01, period: 1.5, wave_height: 0.02, end: damping, flume_length: 6.0, t_end: 18, probes: "G1:1.2,0.3@eta;G2:1.8,0.3@eta"}}
      tf-mps-wc-T1.5: {case: wavemaker, method: mps, set: {depth: 0.3, dp: 0.01, period: 1.5, wave_height: 0.02, end: damping, flume_length: 6.0, t_end: 18, probes: "G1:1.2,0.3@eta;G2:1.8,0.3@eta", scheme: weakly_compressible}}
      tf-mps-T2.0: {case: wavemaker, method: mps, set: {depth: 0.3, dp: 0.01, period: 2.0, wave_height: 0.02, end: damping, flume_length: 7.0, t_end: 22, probes: "G1:1.2,0.3@eta;G2:2.0,0.3@eta"}}
      tf-mps-wc-T2.0: {case: wavemaker, method: mps, set: {depth: 0.3, dp: 0.01, period: 2.0, wave_height: 0.02, end: damping, flume_length: 7.0, t_end: 22, probes: "G1:1.2,0.3@eta;G2:2.0,0.3@eta", scheme: weakly_compressible}}
      tf-mps-T3.0: {case: wavemaker, method: mps, set: {depth: 0.3, dp: 0.01, period: 3.0, wave_height: 0.02, end: damping, flume_length: 9.0, t_end: 30, probes: "G1:1.2,0.3@eta;G2:2.4,0.3@eta"}}
      tf-mps-wc-T3.0: {case: wavemaker, method: mps, set: {depth: 0.3, dp: 0.01, period: 3.0, wave_height: 0.02, end: damping, flume_length: 9.0, t_end: 30, probes: "G1:1.2,0.3@eta;G2:2.4,0.3@eta", scheme: weakly_compressible}}
      # transfer function over kh 0.5-3 at two depths, H = 2.5 dp, the low-dissipation scheme beside the
      # thesis setting (alpha 0.01): h 0.3 m at dp 0.01 (gauge G1 at 4 h), h 1 m at dp 0.02 (G1 at 2 h)
      tf-ld-T0.64: {case: wavemaker, method: sph, set: {depth: 0.3, dp: 0.01, period: 0.64, wave_height: 0.025, end: damping, damping_length: 0.63611, flume_length: 2.313192, t_end: 6.8207, output_dt: 0.01, probes: "G1:1.2,0.3@eta;G2:1.359,0.3@eta", c0: 17, scheme: low_dissipation}}
      tf-th-T0.64: {case: wavemaker, method: sph, set: {depth: 0.3, dp: 0.01, period: 0.64, wave_height: 0.025, end: damping, damping_length: 0.63611, flume_length: 2.313192, t_end: 6.8207, output_dt: 0.01, probes: "G1:1.2,0.3@eta;G2:1.359,0.3@eta", c0: 17, alpha: 0.01}}
      tf-ld-T0.79: {case: wavemaker, method: sph, set: {depth: 0.3, dp: 0.01, period: 0.79, wave_height: 0.025, end: damping, damping_length: 0.939758, flume_length: 2.844576, t_end: 7.2916, output_dt: 0.01, probes: "G1:1.2,0.3@eta;G2:1.435,0.3@eta", c0: 17, scheme: low_dissipation}}
      tf-th-T0.79: {case: wavemaker, method: sph, set: {depth: 0.3, dp: 0.01, period: 0.79, wave_height: 0.025, end: damping, damping_length: 0.939758, flume_length: 2.844576, t_end: 7.2916, output_dt: 0.01, probes: "G1:1.2,0.3@eta;G2:1.435,0.3@eta", c0: 17, alpha: 0.01}}
      tf-ld-T1.0: {case: wavemaker, method: sph, set: {depth: 0.3, dp: 0.01, period: 1.0, wave_height: 0.025, end: damping, damping_length: 1.372949, flume_length: 3.602661, t_end: 8.291, output_dt: 0.01, probes: "G1:1.2,0.3@eta;G2:1.543,0.3@eta", c0: 17, scheme: low_dissipation}}
      tf-th-T1.0: {case: wavemaker, method: sph, set: {depth: 0.3, dp: 0.01, period: 1.0, wave_height: 0.025, end: damping, damping_length: 1.372949, flume_length: 3.602661, t_end: 8.291, output_dt: 0.01, probes: "G1:1.2,0.3@eta;G2:1.543,0.3@eta", c0: 17, alpha: 0.01}}
      tf-ld-T1.5: {case: wavemaker, method: sph, set: {depth: 0.3, dp: 0.01, period: 1.5, wave_height: 0.025, end: damping, damping_length: 2.342131, flume_length: 5.298728, t_end: 11.4201, output_dt: 0.01, probes: "G1:1.2,0.3@eta;G2:1.786,0.3@eta", c0: 17, scheme: low_dissipation}}
      tf-th-T1.5: {case: wavemaker, method: sph, set: {depth: 0.3, dp: 0.01, period: 1.5, wave_height: 0.025, end: damping, damping_length: 2.342131, flume_length: 5.298728, t_end: 11.4201, output_dt: 0.01, probes: "G1:1.2,0.3@eta;G2:1.786,0.3@eta", c0: 17, alpha: 0.01}}
      tf-ld-T2.3: {case: wavemaker, method: sph, set: {depth: 0.3, dp: 0.01, period: 2.3, wave_height: 0.025, end: damping, damping_length: 3.795148, flume_length: 7.841509, t_end: 16.8851, output_dt: 0.01, probes: "G1:1.2,0.3@eta;G2:2.149,0.3@eta", c0: 17, scheme: low_dissipation}}
      tf-th-T2.3: {case: wavemaker, method: sph, set: {depth: 0.3, dp: 0.01, period: 2.3, wave_height: 0.025, end: damping, damping_length: 3.795148, flume_length: 7.841509, t_end: 16.8851, output_dt: 0.01, probes: "G1:1.2,0.3@eta;G2:2.149,0.3@eta", c0: 17, alpha: 0.01}}
      tf1m-ld-T1.16: {case: wavemaker, method: sph, set: {depth: 1.0, dp: 0.02, period: 1.16, wave_height: 0.05, end: damping, damping_length: 2.090621, flume_length: 5.658587, t_end: 10.2759, output_dt: 0.01, probes: "G1:2.0,1.0@eta;G2:2.523,1.0@eta", c0: 31, scheme: low_dissipation}}
      tf1m-th-T1.16: {case: wavemaker, method: sph, set: {depth: 1.0, dp: 0.02, period: 1.16, wave_height: 0.05, end: damping, damping_length: 2.090621, flume_length: 5.658587, t_end: 10.2759, output_dt: 0.01, probes: "G1:2.0,1.0@eta;G2:2.523,1.0@eta", c0: 31, alpha: 0.01}}
      tf1m-ld-T1.45: {case: wavemaker, method: sph, set: {depth: 1.0, dp: 0.02, period: 1.45, wave_height: 0.05, end: damping, damping_length: 3.161598, flume_length: 7.532797, t_end: 11.7461, output_dt: 0.01, probes: "G1:2.0,1.0@eta;G2:2.790,1.0@eta", c0: 31, scheme: low_dissipation}}
      tf1m-th-T1.45: {case: wavemaker, method: sph, set: {depth: 1.0, dp: 0.02, period: 1.45, wave_height: 0.05, end: damping, damping_length: 3.161598, flume_length: 7.532797, t_end: 11.7461, output_dt: 0.01, probes: "G1:2.0,1.0@eta;G2:2.790,1.0@eta", c0: 31, alpha: 0.01}}
      tf1m-ld-T2.3: {case: wavemaker, method: sph, set: {depth: 1.0, dp: 0.02, period: 2.3, wave_height: 0.05, end: damping, damping_length: 6.287742, flume_length: 13.003549, t_end: 17.0428, output_dt: 0.01, probes: "G1:2.0,1.0@eta;G2:3.572,1.0@eta", c0: 31, scheme: low_dissipation}}
      tf1m-th-T2.3: {case: wavemaker, method: sph, set: {depth: 1.0, dp: 0.02, period: 2.3, wave_height: 0.05, end: damping, damping_length: 6.287742, flume_length: 13.003549, t_end: 17.0428, output_dt: 0.01, probes: "G1:2.0,1.0@eta;G2:3.572,1.0@eta", c0: 31, alpha: 0.01}}
      tf1m-ld-T4.17: {case: wavemaker, method: sph, set: {depth: 1.0, dp: 0.02, period: 4.17, wave_height: 0.05, end: damping, damping_length: 12.555486, flume_length: 23.972101, t_end: 29.9078, output_dt: 0.01, probes: "G1:2.0,1.0@eta;G2:5.139,1.0@eta", c0: 31, scheme: low_dissipation}}
      tf1m-th-T4.17: {case: wavemaker, method: sph, set: {depth: 1.0, dp: 0.02, period: 4.17, wave_height: 0.05, end: damping, damping_length: 12.555486, flume_length: 23.972101, t_end: 29.9078, output_dt: 0.01, probes: "G1:2.0,1.0@eta;G2:5.139,1.0@eta", c0: 31, alpha: 0.01}}
      # runtime against error: thesis flume with a damping zone, 12 s (about four waves past gauge G1 at 4 m
      # after the ramped train arrives at 8.1 s), c0 x dp (error against the costliest)
      rte-c0150-dp0.04: {case: wavemaker, method: sph, set: {end: damping, t_end: 12, c0: 150, dp: 0.04}}
      rte-c0150-dp0.02: {case: wavemaker, method: sph, set: {end: damping, t_end: 12, c0: 150, dp: 0.02}}
      rte-c0150-dp0.01: {case: wavemaker, method: sph, set: {end: damping, t_end: 12, c0: 150, dp: 0.01}}
      rte-c060-dp0.04: {case: wavemaker, method: sph, set: {end: damping, t_end: 12, c0: 60, dp: 0.04}}
      rte-c060-dp0.02: {case: wavemaker, method: sph, set: {end: damping, t_end: 12, c0: 60, dp: 0.02}}
      rte-c060-dp0.01: {case: wavemaker, method: sph, set: {end: damping, t_end: 12, c0: 60, dp: 0.01}}
      rte-c030-dp0.04: {case: wavemaker, method: sph, set: {end: damping, t_end: 12, c0: 30, dp: 0.04}}
      rte-c030-dp0.02: {case: wavemaker, method: sph, set: {end: damping, t_end: 12, c0: 30, dp: 0.02}}
      rte-c030-dp0.01: {case: wavemaker, method: sph, set: {end: damping, t_end: 12, c0: 30, dp: 0.01}}
      ciemito-sph: {case: wavemaker_ciemito, method: sph, set: {dp: 0.0075, t_end: 8.5}}
      ciemito-mps: {case: wavemaker_ciemito, method: mps, set: {dp: 0.0075, t_end: 8.5}}
      ciemito-mps-wc: {case: wavemaker_ciemito, method: mps, set: {dp: 0.0075, t_end: 8.5, scheme: weakly_compressible}}
  efficiency:
    # thesis 3.3, Fig. 22-23: ns per particle-step vs size; front error vs wall time
    bench: {sizes: [1, 2, 4], threads: [1, 2], repeats: 3, methods: [sph, mps]}
    accuracy:
      set: {t_end: 0.3, vtk: false, snapshot_dt: 0.1}
      dp: [0.0075, 0.005, 0.00375, 0.0025]
      methods: [sph, mps]
      schemes: {mps: [standard, weakly_compressible]}
  runtime_error:
    # every study's grid: three halvings of dp, c0 for SPH at Mach 1/10 to 1/40 of the case's scale
    # beside the case's own setting (the thesis'), both SPH walls, SPH's schemes of pair terms (one
    # line each in the report), MPS's time step (mps.cfl, or mps.dt_max where the flow is slow and
    # dt_max sets the step), MPS's schemes (standard, weakly_compressible); sized for the SLURM profile
    set: {vtk: false}
    grids:
      dambreak: {case: dambreak, methods: [sph, mps], dp: [0.015, 0.0075, 0.00375, 0.001875],
                 grid: {c0_factor: [10, 20, 40], wall: [dbc, adami], scheme: [thesis, low_dissipation, riemann],
                        mps.cfl: [0.1, 0.4],
                        mps.scheme: [standard, weakly_compressible]}}
      hydrostatic: {case: hydrostatic, methods: [sph, mps], dp: [0.04, 0.02, 0.01],
                    grid: {c0_factor: [10, 20, 40], wall: [dbc, adami], mps.dt_max: [0.0005, 0.002],
                        mps.scheme: [standard, weakly_compressible]}}
      buchner: {case: buchner, methods: [sph, mps], dp: [0.04, 0.02, 0.01],
                set: {max_density_deviation: 0.5, parts_out_max: 0.005},
                grid: {c0_factor: [10, 20, 40], wall: [dbc, adami], mps.cfl: [0.1, 0.4],
                        mps.scheme: [standard, weakly_compressible]}}
      sloshing: {case: sloshing, methods: [sph, mps], dp: [0.01, 0.005, 0.0025],
                 grid: {c0_factor: [10, 20, 46], scheme: [thesis, low_dissipation, riemann], mps.cfl: [0.1, 0.4],
                        mps.scheme: [standard, weakly_compressible]}}
      faltinsen: {case: sloshing_faltinsen, methods: [sph, mps], dp: [0.04, 0.02, 0.01],
                  grid: {c0_factor: [10, 20, 40], scheme: [thesis, low_dissipation, riemann], mps.cfl: [0.1, 0.4],
                        mps.scheme: [standard, weakly_compressible]}}
      spheric10: {case: sloshing_spheric10, methods: [sph, mps], dp: [0.012, 0.006, 0.003],
                  grid: {c0_factor: [10, 20, 40], mps.cfl: [0.1, 0.4],
                        mps.scheme: [standard, weakly_compressible]}}
      standing_wave: {case: standing_wave, methods: [sph, mps], dp: [0.02, 0.01, 0.005],
                      grid: {scheme: [thesis, low_dissipation, riemann], c0_factor: [10, 20, 40],
                             mps.dt_max: [0.0005, 0.002],
                        mps.scheme: [standard, weakly_compressible]}}
      flume: {case: wavemaker, methods: [sph, mps], dp: [0.04, 0.02, 0.01],
              set: {depth: 0.3, flume_length: 3.0, period: 1.5, wave_height: 0.03, ramp_periods: 1,
                    end: damping, t_end: 10.0, probes: "G1:1.2,0.3@eta"},
              grid: {c0_factor: [5, 10, 20], scheme: [thesis, low_dissipation, riemann], mps.cfl: [0.1, 0.4],
                        mps.scheme: [standard, weakly_compressible]}}
  stability:
    # stress maps (pcbench stress): each grid point run and classified stable / degraded / unstable
    set: {vtk: false}
    maps:
      dambreak-sph-cfl-c0: {case: dambreak, method: sph, set: {dp: 0.01, t_end: 1.0},
                            grid: {cfl: [0.05, 0.1, 0.2, 0.4, 0.8], c0_factor: [5, 10, 20, 40, 80]}}
      dambreak-sph-alpha-dp: {case: dambreak, method: sph, set: {t_end: 1.0},
                              grid: {alpha: [0.001, 0.01, 0.1, 0.5], dp: [0.02, 0.01, 0.005]}}
      dambreak-sph-kernel-delta-wall: {case: dambreak, method: sph, set: {dp: 0.01, t_end: 1.0},
                                       grid: {kernel: [wendland, cubic, quadratic, gaussian],
                                              delta: [0, 0.1], wall: [dbc, adami]}}
      hydrostatic-sph-cfl-c0-wall: {case: hydrostatic, method: sph, set: {dp: 0.02, t_end: 2.0},
                                    grid: {cfl: [0.1, 0.2, 0.4, 0.8], c0_factor: [5, 10, 20, 40],
                                           wall: [dbc, adami]}}
      sloshing-sph-cfl-c0: {case: sloshing, method: sph, set: {dp: 0.01, t_end: 2.6},
                            grid: {cfl: [0.1, 0.2, 0.4], c0_factor: [10, 20, 46, 80]}}
      sloshing-sph-alpha-delta-wall: {case: sloshing, method: sph, set: {dp: 0.01, t_end: 2.6},
                                      grid: {alpha: [0.01, 0.1, 0.5], delta: [0, 0.1], wall: [dbc, adami]}}
      hydrostatic-mps-cfl-dtmax: {case: hydrostatic, method: mps, set: {dp: 0.02, t_end: 2.0},
                                  grid: {cfl: [0.05, 0.1, 0.2, 0.4], dt_max: [2.5e-4, 5.0e-4, 1.0e-3, 2.0e-3]}}
      hydrostatic-mps-relaxation-tol: {case: hydrostatic, method: mps, set: {dp: 0.02, t_end: 2.0},
                                       grid: {relaxation: [0, 0.01, 0.05, 0.2], ppe_tol: [1.0e-10, 1.0e-8, 1.0e-6, 1.0e-4]}}
      hydrostatic-mps-collision: {case: hydrostatic, method: mps, set: {dp: 0.02, t_end: 2.0},
                                  grid: {collision_a: [0, 0.5, 0.8, 0.97, 1.2], collision_b: [0, 0.2, 0.5, 1.0]}}
      hydrostatic-mps-surface: {case: hydrostatic, method: mps, set: {dp: 0.02, t_end: 2.0},
                                grid: {beta1: [0.9, 0.95, 0.97, 0.99], beta2: [0.7, 0.8, 0.85, 0.9]}}
      dambreak-mps-cfl-dtmax: {case: dambreak, method: mps, set: {dp: 0.01, t_end: 1.0},
                               grid: {cfl: [0.05, 0.1, 0.2, 0.4], dt_max: [2.5e-4, 5.0e-4, 1.0e-3, 2.0e-3]}}
      dambreak-mps-collision: {case: dambreak, method: mps, set: {dp: 0.01, t_end: 1.0},
                               grid: {collision_a: [0, 0.5, 0.97, 1.2], collision_b: [0, 0.2, 0.5]}}
      sloshing-mps-cfl-dtmax: {case: sloshing, method: mps, set: {dp: 0.01, t_end: 2.6},
                               grid: {cfl: [0.1, 0.2, 0.4], dt_max: [5.0e-4, 1.0e-3, 2.0e-3]}}
      sloshing-mps-relaxation-surface: {case: sloshing, method: mps, set: {dp: 0.01, t_end: 2.6},
                                        grid: {relaxation: [0.01, 0.1], beta1: [0.95, 0.97], beta2: [0.8, 0.85, 0.9]}}
      # weakly-compressible MPS: Courant number against the speed of sound (Mach 1/5 to 1/40), and its
      # density diffusion against its artificial viscosity
      hydrostatic-mps-wc-cfl-c0: {case: hydrostatic, method: mps, set: {dp: 0.02, t_end: 2.0, scheme: weakly_compressible},
                                  grid: {cfl: [0.1, 0.2, 0.4, 0.8], eos_c0_factor: [5, 10, 20, 40]}}
      dambreak-mps-wc-cfl-c0: {case: dambreak, method: mps, set: {dp: 0.01, t_end: 1.0, scheme: weakly_compressible},
                               grid: {cfl: [0.1, 0.2, 0.4, 0.8], eos_c0_factor: [5, 10, 20, 40]}}
      dambreak-mps-wc-delta-alpha: {case: dambreak, method: mps, set: {dp: 0.01, t_end: 1.0, scheme: weakly_compressible},
                                    grid: {eos_delta: [0, 0.05, 0.1, 0.2], eos_alpha: [0, 0.01, 0.05]}}
      sloshing-mps-wc-cfl-c0: {case: sloshing, method: mps, set: {dp: 0.01, t_end: 2.6, scheme: weakly_compressible},
                               grid: {cfl: [0.1, 0.2, 0.4], eos_c0_factor: [10, 20, 40]}}
