# The small sweep of tests/cluster/run_slurm_test.sh: run once through the SLURM profile and once
# locally, and the two results/ compared file by file. The keys not given take the schema's
# defaults (the S175 at Fn 0.25).
waves:                           # two wave cases: wl1.00_h20 (bottom slams) and wl2.00_h20
  wavelength_over_length: [1.0, 2.0]
  wavelength_over_height: [20]
jobs:
  ensemble: false                # the base alone: no method variants
sea_states:                      # one short irregular sea: its realization and statistics jobs too
  - {id: hs5_tp10, hs_m: 5.0, tp_s: 10.0, duration_s: 600.0}
