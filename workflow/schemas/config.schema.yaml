$schema: "https://json-schema.org/draft/2020-12/schema"
description: >-
  twostep configuration. Units are in the key names. Every key has a type, bounds and a
  default; unknown keys are errors.
type: object
additionalProperties: false
required: [ship, speed, waves]
properties:
  ship:
    type: object
    additionalProperties: false
    default: {}
    properties:
      name:
        type: string
        minLength: 1
        default: "S175"
        description: "Name of the ship in the figures' titles; a hull of your own (ship.offsets_csv) left with the default is named after its offsets file"
      offsets_csv:
        type: ["string", "null"]
        default: null
        description: "Hull offsets CSV (columns station, x_from_ap_m, z_above_base_m, half_breadth_m); null for the embedded S175"
      length_m: {type: number, exclusiveMinimum: 0, default: 175.0, description: "Length between perpendiculars Lpp [m]"}
      breadth_m: {type: number, exclusiveMinimum: 0, default: 25.4, description: "Moulded breadth B [m]"}
      draught_m: {type: number, exclusiveMinimum: 0, default: 9.5, description: "Design draught T [m]"}
      depth_m: {type: number, exclusiveMinimum: 0, default: 15.4, description: "Moulded depth D to the deck [m]"}
      kg_m: {type: number, exclusiveMinimum: 0, default: 9.55, description: "Height of the centre of gravity above the baseline [m]"}
      pitch_gyradius_over_length:
        {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.24, description: "Pitch radius of gyration about the CG over Lpp [-]"}
      water_density_kg_m3: {type: number, exclusiveMinimum: 0, default: 1025.0, description: "Sea water density [kg/m^3]"}
  speed:
    type: object
    additionalProperties: false
    default: {}
    properties:
      froude_number: {type: number, minimum: 0, maximum: 1.0, default: 0.25, description: "Froude number U/sqrt(g Lpp) [-]"}
  waves:
    type: object
    additionalProperties: false
    default: {}
    properties:
      wavelength_over_length:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, maximum: 10}
        default: [0.5, 1.0, 2.0]
        description: "Wavelengths of the regular-wave cases over Lpp, distinct; a case id gives lambda/L with two decimals (wl1.00) or, where that is not exact, every digit of it (wl1.004) [-]"
      wavelength_over_height:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, minimum: 7}
        default: [30, 20, 10]
        description: "Wavelength over wave height lambda/H of the cases, distinct; 7 is the breaking limit H/lambda = 1/7 [-]"
  hull:
    type: object
    additionalProperties: false
    default: {}
    properties:
      n_strips: {type: integer, minimum: 10, maximum: 400, default: 40, description: "Number of equal-width strips between the aft and forward ends of the offsets [-]"}
      flare_extension:
        enum: [top_slope, vertical]
        default: top_slope
        description: "How each section is continued from the top of the offsets to the deck"
      mass_csv:
        type: ["string", "null"]
        default: null
        description: "Mass distribution CSV (columns x_m, mass_kg_m); null for the study's trapezoidal distribution"
      stiffness_csv:
        type: ["string", "null"]
        default: null
        description: "Stiffness CSV (columns x_m, ei_nm2, shear_area_m2); null for the parametric default"
      youngs_modulus_pa: {type: number, exclusiveMinimum: 0, default: 2.06e+11, description: "Young's modulus of the hull steel [Pa]"}
      shear_modulus_pa: {type: number, exclusiveMinimum: 0, default: 7.9e+10, description: "Shear modulus of the hull steel [Pa]"}
      midship_inertia_m4: {type: number, exclusiveMinimum: 0, default: 60.0, description: "Midship vertical second moment of area [m^4]"}
      stiffness_factor: {type: number, exclusiveMinimum: 0, maximum: 10, default: 1.0, description: "Factor on the hull girder's bending stiffness EI and shear stiffness kappa G A together (parametric or from hull.stiffness_csv), for a sensitivity or a variant of the assumed stiffness: the mode shapes stay, every wet frequency scales with its square root [-]"}
      midship_shear_area_m2: {type: number, exclusiveMinimum: 0, default: 1.0, description: "Midship effective vertical shear area [m^2]"}
      stiffness_end_fraction: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.2, description: "EI and shear area at AP and FP over the midship values [-]"}
      stiffness_parallel_from_x_over_l: {type: number, minimum: 0, maximum: 1, default: 0.3, description: "Aft end of the constant-stiffness midbody, x/Lpp [-]"}
      stiffness_parallel_to_x_over_l: {type: number, minimum: 0, maximum: 1, default: 0.7, description: "Forward end of the constant-stiffness midbody, x/Lpp [-]"}
  hydro:
    type: object
    additionalProperties: false
    default: {}
    properties:
      mapping_terms: {type: integer, minimum: 2, maximum: 10, default: 4, description: "Odd mapping coefficients a1, a3, ... of the close-fit conformal mapping; 2 is Lewis [-]"}
      omega_min_rad_s: {type: number, exclusiveMinimum: 0, default: 0.05, description: "Lowest frequency of the sectional-coefficient grid [rad/s]"}
      omega_max_rad_s: {type: number, exclusiveMinimum: 0, default: 4.0, description: "Highest frequency of the sectional-coefficient grid [rad/s]"}
      n_omega: {type: integer, minimum: 100, maximum: 2000, default: 120, description: "Number of frequencies of the grid [-]"}
      n_impact_draughts: {type: integer, minimum: 10, maximum: 1000, default: 80, description: "Immersions from the keel to the deck in the impact added-mass table [-]"}
  linear:
    type: object
    additionalProperties: false
    default: {}
    properties:
      formulation: {enum: [relative_motion, stf], default: relative_motion, description: "Strip-theory formulation: relative_motion (IST2, Gerritsma-Beukelman) or stf (Salvesen-Tuck-Faltinsen 1970)"}
      smith_correction: {type: boolean, default: false, description: "Reduce the wave pressure with depth (Smith effect) in the exciting force"}
      wavelength_over_length_min: {type: number, exclusiveMinimum: 0, default: 0.3, description: "Shortest wavelength of the transfer-function grid over Lpp [-]"}
      wavelength_over_length_max: {type: number, exclusiveMinimum: 0, default: 3.0, description: "Longest wavelength of the transfer-function grid over Lpp [-]"}
      n_wavelengths: {type: integer, minimum: 60, maximum: 2000, default: 60, description: "Wavelengths in the transfer-function grid, besides the case wavelengths [-]"}
      time_step_s: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.01, description: "Time step of the regular-wave time histories, of the slam loads and of the whipping response; at most a tenth of the wet period of the highest elastic mode whipping uses (checked before the run against the modes estimated from the hull: 0.016 s for the S175's 6-node mode at 6.2 Hz) [s]"}
      n_periods: {type: integer, minimum: 10, maximum: 1000, default: 10, description: "Encounter periods covered by the time histories [-]"}
  modes:
    type: object
    additionalProperties: false
    default: {}
    properties:
      beam: {enum: [timoshenko, euler_bernoulli], default: timoshenko, description: "Beam theory of the hull-girder finite elements"}
      n_elements: {type: integer, minimum: 10, maximum: 1000, default: 60, description: "Beam finite elements along the hull [-]"}
      n_elastic_modes: {type: integer, minimum: 1, maximum: 20, default: 7, description: "Elastic modes computed, after the two rigid modes; two more than whipping uses, for its convergence check [-]"}
      added_mass_factor: {type: number, minimum: 0, maximum: 2, default: 1.0, description: "3-D reduction factor on the sectional infinite-frequency added mass for the wet modes [-]"}
      section_gyradius_over_depth: {type: number, minimum: 0, maximum: 1, default: 0.289, description: "Radius of gyration of the sectional mass about its horizontal axis over the depth, for the rotary inertia of Timoshenko elements [-]"}
  slamming:
    type: object
    additionalProperties: false
    default: {}
    properties:
      forebody_from_x_over_l: {type: number, minimum: 0.5, maximum: 1.0, default: 0.6, description: "Aft end of the strips examined for slamming, x/Lpp from the AP; they run from there to the forward end (the linear stage gives strips from 0.5 L). 0.6 L takes in the whole bow flare and Ochi's station 0.85 L with margin [-]"}
      threshold_velocity_coefficient: {type: number, minimum: 0, maximum: 1, default: 0.093, description: "Ochi's threshold re-entry velocity of a bottom slam over sqrt(g Lpp): 0.093 is his 12 ft/s for the 520 ft Mariner, Froude-scaled (3.85 m/s for the S175) [-]"}
      bottom_model: {enum: [von_karman, wagner, ochi_motter, none], default: von_karman, description: "Bottom-slamming force during the bottom phase of a bottom slam: von_karman (wedge momentum theory with the flat-plate added mass, the same momentum theory as the flare force of the two-step method; default), wagner (with Wagner's pile-up, pi^2/4 = 2.47 times more, which over-predicts at the 6-10 deg deadrise of the S175 forebody where air cushioning and 3-D relief act), ochi_motter (p = rho k0 V^2 / 2 over the wetted breadth), none (momentum force only)"}
      bottom_height_over_draught: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.1, description: "Height above the keel, over the local draught, of the bottom region: the chord from the keel to the contour there gives the local deadrise, and within it the bottom model replaces the momentum force; 0.1 keeps the wedge to the near-keel part of a bow section [-]"}
      min_deadrise_deg: {type: number, minimum: 0.5, maximum: 45, default: 5.0, description: "Lower bound of the local deadrise: the wedge force grows as 1/tan^2(beta), and below a few degrees air cushioning, not the wedge theory, limits a flat-bottom impact [deg]"}
      ochi_motter_k0: {type: ["number", "null"], exclusiveMinimum: 0, default: null, description: "Pressure coefficient k0 = p/(rho V^2/2) of the ochi_motter model; required with that model, no default because the published section-shape correlation could not be verified [-]"}
      momentum_slamming: {type: boolean, default: true, description: "Apply the momentum (flare) slamming force (dm_inf/dd)(dd/dt)^2 during every entry; on, as the two-step methods do"}
      swell_up_factor: {type: number, minimum: 1.0, maximum: 2.0, default: 1.0, description: "Dynamic swell-up factor on the relative motion and its rate; 1 (the default) is off, the linear relative motion as it is [-]"}
  whipping:
    type: object
    additionalProperties: false
    default: {}
    properties:
      log_decrement: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.051, description: "Logarithmic decrement of every elastic mode, the study's value [-]"}
      n_elastic_modes: {type: integer, minimum: 1, maximum: 20, default: 5, description: "Elastic modes in the modal superposition of the whipping moments (at most modes.n_elastic_modes); 5 puts every VBM item within 3 % of 7. The accelerations take the modes up to whipping.acceleration_cutoff_hz instead [-]"}
      initial_state: {enum: [periodic, rest], default: periodic, description: "periodic: the steady state under slams repeating every encounter period, which a long run settles to; rest: every mode at rest at t = 0"}
      rigid_modes: {type: boolean, default: true, description: "Include the rigid heave and pitch modes, the inertia relief of the slam force; must be true (false is refused before the run): a free ship's slam response without its rigid modes is not in equilibrium, its whipping moment does not vanish at the free ends"}
      acceleration_cutoff_hz:
        type: number
        exclusiveMinimum: 0
        maximum: 100
        default: 5.0
        description: "Highest wet frequency of the elastic modes whose acceleration the two-step VaFP and VaAP add (with the rigid modes'); the VBM keeps whipping.n_elastic_modes. Below the wet frequency of the highest mode the modes stage computes (modes.n_elastic_modes). 5 Hz takes the S175's 2- to 5-node modes: a beam model gives the hull girder's global vertical modes, not the local vibration above them, and the accelerations of an impulsive bow load do not converge in the modes (VaFP at lambda/L = 1, H/lambda = 1/20 grows from 52 to 64 m/s^2 from 5 to 15 modes), so the value read depends on this choice of ours [Hz]"
  stiffness_scan:
    type: object
    additionalProperties: false
    default: {}
    properties:
      factor_min: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.7, description: "Smallest factor on the hull-girder bending and shear stiffness (EI and kappa G A together) of the stiffness scan; every wet frequency scales with its square root [-]"}
      factor_max: {type: number, minimum: 1, maximum: 10, default: 1.3, description: "Largest factor of the stiffness scan; 0.7-1.3 covers the 40-80 m^4 range of midship inertia estimates for a 175 m container ship around the default 60 m^4 [-]"}
      n_factors:
        type: integer
        minimum: 2
        maximum: 2000
        default: 61
        description: "Equally spaced factors from factor_min to factor_max (factor 1 is always added): 61 step the 2-node frequency by about 0.5 %, so that three points fall within the half-power width of a resonance of the periodic whipping with the encounter period, (1 - rho)/(pi N sqrt(rho)) of the frequency with N cycles of the mode a period and rho = exp(-delta N): 1.6 % at lambda/L = 1 (N = 6.2) and 2 (N = 9.8); a finer scan resolves the peaks better and costs proportionally (121: about 0.5 s per case) [-]"
  output:
    type: object
    additionalProperties: false
    default: {}
    properties:
      strip_histories: {type: boolean, default: false, description: "Also write the every-strip time histories: relative_motion.csv.gz (linear), whipping_modes.csv.gz and whipping_sections.csv.gz over the whole record (whipping); off, they hold about 300 MB for the nine default cases, and the slamming stage builds the relative motions from response.csv"}
  jobs:
    type: object
    additionalProperties: false
    default: {}
    properties:
      figures_per_batch: {type: integer, minimum: 1, maximum: 10000, default: 10, description: "Wave cases whose figures (slamming, time history) one figure job draws: a figure job starts matplotlib (about 0.7 s, twice a stage job's start-up), so figures are batched twice as coarsely as the stages; the nine default cases make one job of each kind [-]"}
      ensemble: {type: boolean, default: true, description: "Run the method variants of 'variants' beside the base (the ensemble); false runs the base alone, e.g. with --config 'jobs={ensemble: false}' while tuning (a --config cannot empty the variants: Snakemake merges mappings)"}
      cases_per_batch: {type: integer, minimum: 1, maximum: 10000, default: 5, description: "Wave cases a per-case stage runs in one job: a job's start-up (about 0.5 s) is paid once per batch, every case keeps its own files; 5 splits the nine default cases into two jobs for -j2, and a cluster sweep wants larger batches [-]"}
      realizations_per_batch: {type: integer, minimum: 1, maximum: 10000, default: 1, description: "Realizations of the sea states a sea-state job runs: a 3-hour realization is several seconds of work, so one a job fills the cores [-]"}
  variants:
    type: object
    # the default ensemble (the README gives the reason for each)
    default:
      stf_smith: {linear: {formulation: stf, smith_correction: true}}
      wagner: {slamming: {bottom_model: wagner}}
      rest: {whipping: {initial_state: rest}}
      vertical_flare: {hull: {flare_extension: vertical}}
      stiffness_0p7: {hull: {stiffness_factor: 0.7}}
      stiffness_1p3: {hull: {stiffness_factor: 1.3}}
      added_mass_0p72: {modes: {added_mass_factor: 0.72}}
    propertyNames: {pattern: "^[a-z][a-z0-9_]*$", not: {const: base}}
    additionalProperties: {type: object}
    description: "Method variants run beside the base (the top-level config): name -> the keys it changes, a partial config of the sections hull, hydro, linear, modes, slamming, whipping (each key checked as at the top level). Variant v writes its tables under results/variants/v/ and reads the base's for every stage it does not change; results/ensemble/ gathers the spread. Names: lower case letters, digits and _, not base"
  sea_states:
    type: array
    # the README's "Irregular seas" gives the reason for the default sea state
    default:
      - {id: hs5p8_tp10p6, hs_m: 5.8, tp_s: 10.6, spectrum: jonswap, gamma: 3.3, duration_s: 10800.0, realizations: 1, seed: 1}
    description: "Irregular head seas at the configured speed (results/seastates/<id>/): a list of sea states, each a mapping of the keys below; [] runs none"
    items:
      type: object
      additionalProperties: false
      required: [id, hs_m, tp_s]
      properties:
        id: {type: string, pattern: "^[a-z][a-z0-9_]*$", description: "Name of the sea state: its folder results/seastates/<id>/ (lower case letters, digits and _, starting with a letter)"}
        hs_m: {type: number, exclusiveMinimum: 0, maximum: 30, description: "Significant wave height Hs = 4 sqrt(m0) [m]"}
        tp_s: {type: number, exclusiveMinimum: 0, maximum: 40, description: "Peak period Tp of the wave spectrum [s]"}
        spectrum: {enum: [jonswap, pierson_moskowitz], default: jonswap, description: "Wave spectrum: JONSWAP with peak enhancement gamma, or Pierson-Moskowitz (JONSWAP with gamma = 1), both in Hs and Tp as DNV-RP-C205"}
        gamma: {type: number, minimum: 1, maximum: 10, default: 3.3, description: "JONSWAP peak enhancement factor (ignored by pierson_moskowitz); 3.3 is the mean of the JONSWAP measurements [-]"}
        duration_s: {type: number, minimum: 60, maximum: 1000000, default: 10800.0, description: "Length of each realization [s]; 3 hours is the usual duration of a design sea state"}
        realizations: {type: integer, minimum: 1, maximum: 1000, default: 1, description: "Independent realizations (random wave amplitudes and phases) of the sea state [-]"}
        seed: {type: integer, minimum: 0, maximum: 4294967295, default: 1, description: "Seed of the random waves: realization k (1, 2, ...) draws from numpy.random.default_rng([seed, k]), so every run of the same config has the same waves [-]"}
