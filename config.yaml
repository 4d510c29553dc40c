# twostep configuration: the 1999 comparative study (Watanabe & Guedes Soares), S175 at Fn 0.25.
# Every key is described, with its bounds and default, in workflow/schemas/config.schema.yaml
# and in the README. Units are in the key names.

ship:
  offsets_csv: null              # null: the embedded S175 (src/twostep/data/s175_offsets.csv)
  length_m: 175.0                # Lpp
  breadth_m: 25.4
  draught_m: 9.5
  depth_m: 15.4                  # moulded depth: the flare extension reaches the deck here
  kg_m: 9.55
  pitch_gyradius_over_length: 0.24
  water_density_kg_m3: 1025.0
  name: S175                     # in the figures' titles

speed:
  froude_number: 0.25

waves:                           # the cases are every combination of the two lists
  wavelength_over_length: [0.5, 1.0, 2.0]
  wavelength_over_height: [30, 20, 10]

hull:
  n_strips: 40
  flare_extension: top_slope     # top_slope | vertical
  mass_csv: null                 # null: the study's trapezoidal distribution
  stiffness_csv: null            # null: the parametric default below
  youngs_modulus_pa: 2.06e+11
  shear_modulus_pa: 7.9e+10
  midship_inertia_m4: 60.0
  midship_shear_area_m2: 1.0
  stiffness_end_fraction: 0.2    # EI and shear area at AP and FP as a fraction of midship
  stiffness_parallel_from_x_over_l: 0.3
  stiffness_parallel_to_x_over_l: 0.7
  stiffness_factor: 1.0          # on EI and the shear stiffness together (the ensemble's stiffness variants)

hydro:
  mapping_terms: 4               # odd coefficients a1, a3, ... of the close-fit mapping (2 = Lewis)
  omega_min_rad_s: 0.05
  omega_max_rad_s: 4.0
  n_omega: 120
  n_impact_draughts: 80          # immersions from the keel to the deck in the impact table

linear:
  formulation: relative_motion   # relative_motion (IST2, Gerritsma-Beukelman) | stf
  smith_correction: false
  wavelength_over_length_min: 0.3
  wavelength_over_length_max: 3.0
  n_wavelengths: 60
  time_step_s: 0.01
  n_periods: 10

modes:
  beam: timoshenko               # timoshenko | euler_bernoulli
  n_elements: 60
  n_elastic_modes: 7
  added_mass_factor: 1.0         # 3-D reduction of the sectional added mass for the wet modes
  section_gyradius_over_depth: 0.289  # rotary inertia: mass spread evenly over the depth (1/sqrt(12))

slamming:
  forebody_from_x_over_l: 0.6    # strips from 0.6 L to the forward end
  threshold_velocity_coefficient: 0.093  # Ochi: times sqrt(g L)
  bottom_model: von_karman       # von_karman | wagner | ochi_motter | none
  bottom_height_over_draught: 0.1  # near-keel region: local deadrise and bottom phase
  min_deadrise_deg: 5.0
  ochi_motter_k0: null           # required with bottom_model: ochi_motter
  momentum_slamming: true
  swell_up_factor: 1.0           # 1: no dynamic swell-up

whipping:
  log_decrement: 0.051          # the study's value, for every elastic mode
  n_elastic_modes: 5
  initial_state: periodic        # periodic | rest
  rigid_modes: true
  acceleration_cutoff_hz: 5.0    # VaFP, VaAP: the rigid modes and the elastic modes up to 5 Hz (2- to 5-node)

stiffness_scan:                  # VBM5 with EI and kappa G A times each factor (reuses modes and slam loads)
  factor_min: 0.7
  factor_max: 1.3
  n_factors: 61

output:
  strip_histories: false         # also write the every-strip time histories (about 300 MB here)

jobs:
  ensemble: true                 # the method variants below beside the base; false: the base alone
  cases_per_batch: 5             # wave cases per job of a per-case stage: two jobs for -j2
  figures_per_batch: 10          # wave cases per figure job (matplotlib starts slowly): one job

# Method variants beside the base (the model-uncertainty ensemble, results/ensemble/): each gives
# only the keys it changes and recomputes only the stages they reach (README: "The model-uncertainty
# ensemble"). `variants: {}` runs the base alone.
variants:
  stf_smith:                     # the other strip theory of the study's codes: STF with Smith's correction
    linear: {formulation: stf, smith_correction: true}
  wagner:                        # Wagner's bottom impact (with pile-up) instead of von Karman's
    slamming: {bottom_model: wagner}
  rest:                          # whipping from rest at t = 0 instead of the periodic steady state
    whipping: {initial_state: rest}
  vertical_flare:                # the hull above the given offsets continued vertically, not along its top slope
    hull: {flare_extension: vertical}
  stiffness_0p7:                 # the assumed hull-girder stiffness (EI and kappa G A) 30 % lower
    hull: {stiffness_factor: 0.7}
  stiffness_1p3:                 # and 30 % higher
    hull: {stiffness_factor: 1.3}
  added_mass_0p72:               # the 2-D added mass of the wet modes reduced for 3-D flow (J ~ 0.72 at L/B ~ 7)
    modes: {added_mass_factor: 0.72}

# Irregular head seas at the configured speed (results/seastates/<id>/; README: "Irregular seas").
# `sea_states: []` runs none.
sea_states:
  - id: hs5p8_tp10p6             # the peak wavelength is the ship's length (README: "Irregular seas")
    hs_m: 5.8                    # significant wave height
    tp_s: 10.6                   # peak period
    spectrum: jonswap            # jonswap | pierson_moskowitz
    gamma: 3.3
    duration_s: 10800.0          # 3 hours
    realizations: 1
    seed: 1                      # realization k draws from numpy.random.default_rng([seed, k])
