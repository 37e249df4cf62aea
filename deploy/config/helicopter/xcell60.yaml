# X-Cell 60 SE small aerobatic helicopter: plant parameters for heli_model (Gavrilets 2001
# model family). Must stay equal to heli::model::xcell60_params() (unit.config.model_yaml).
# Sources: "G-HB" = Gavrilets, Handbook of UAVs (2015), values seen in public code citing it, as
# quoted in shared/notes/adrc-and-model.md; "G-2001" = Gavrilets et al. AIAA GNC 2001 table as
# commonly quoted (notes say: verify); "assumed" = chosen here, reason given.
# Frames: FRD body; "arm" = behind the cg, "height" = above the cg.

mass_kg: 8.2                     # [kg] G-HB
inertia_kgm2:                    # diagonal [kg·m^2], Ixz neglected as in the paper (sec. 2.3); G-HB
  xx: 0.18
  yy: 0.34
  zz: 0.28
gravity_mps2: 9.81               # [m/s^2] standard
air_density_kgpm3: 1.204         # [kg/m^3] G-HB (sea level, 20 degC)

main_rotor:
  radius_m: 0.775                # [m] G-HB
  speed_radps: 167.0             # [rad/s] G-HB, governed
  chord_m: 0.058                 # [m] G-2001
  blade_count: 2                 # [-] G-2001
  lift_slope_per_rad: 5.5        # [1/rad] G-2001
  profile_drag_coeff: 0.024      # [-] C_D0, G-2001
  ct_max: 0.0055                 # [-] G-2001
  hub_height_m: 0.235            # [m] G-HB
  hub_stiffness_nm_per_rad: 54.0 # [N·m/rad] K_beta, G-2001
  flap_time_constant_s: 0.1      # [s] tau_e with stabiliser bar, G-2001 (approx.)
  a_lon_rad_per_rad: 4.2         # [rad/rad] G-2001
  a_lat_rad_per_rad: 0.0         # [rad/rad] assumed: the quoted identified model is decoupled
  b_lat_rad_per_rad: 4.2         # [rad/rad] G-2001
  b_lon_rad_per_rad: 0.0         # [rad/rad] assumed, as a_lat
  blowback_scale: 0.2            # [-] K_mu, assumed (Gavrilets-style scaling of da1s/dmu)
  spin: ccw_from_above           # per project brief. NOTE: most model helis (rcheliwiki.com "Rotor
                                 # directions") turn clockwise from above; cw_from_above flips
                                 # the torque, the trim pedal sign and the hover roll

tail_rotor:
  radius_m: 0.13                 # [m] G-HB
  gear_ratio: 4.66               # [-] Omega_tr/Omega_mr, G-HB
  chord_m: 0.029                 # [m] G-2001
  blade_count: 2                 # [-] assumed (X-Cell has a two-blade tail rotor)
  lift_slope_per_rad: 5.0        # [1/rad] G-2001
  ct_max: 0.05                   # [-] assumed; hover needs about 0.011
  arm_m: 0.91                    # [m] G-HB
  height_m: 0.08                 # [m] G-HB

fuselage:
  drag_area_x_m2: 0.1            # [m^2] G-HB
  drag_area_y_m2: 0.22           # [m^2] G-HB
  drag_area_z_m2: 0.15           # [m^2] G-HB

fin:
  area_m2: 0.012                 # [m^2] G-2001
  lift_slope_per_rad: 2.0        # [1/rad] G-2001
  stall_angle_rad: 0.29          # [rad] assumed: atan(0.3), the Gavrilets-style stall rule
  arm_m: 0.91                    # [m] assumed: at the tail-rotor station
  height_m: 0.05                 # [m] assumed
  downwash_factor: 0.0           # [-] assumed: fin outside the main-rotor wake

stabiliser:
  area_m2: 0.01                  # [m^2] G-2001
  lift_slope_per_rad: 3.0        # [1/rad] G-2001
  stall_angle_rad: 0.29          # [rad] assumed, as the fin
  arm_m: 0.71                    # [m] G-2001
  height_m: 0.0                  # [m] assumed
  downwash_factor: 1.0           # [-] assumed: 0.71 m < R, inside the rotor wake

servo:                           # first-order blade-pitch servo, all channels
  time_constant_s: 0.025         # [s] assumed (digital RC servos, 0.02-0.03 s)
  rate_limit_radps: 6.0          # [rad/s] of blade pitch, assumed

limits:                          # blade-pitch travel [rad], assumed
  collective: {min_rad: -0.1745, max_rad: 0.2618}  # -10..+15 deg; hover needs ~5.6 deg
  lon_cyclic: {min_rad: -0.06, max_rad: 0.06}      # x A_lon 4.2 = +-0.25 rad TPP tilt
  lat_cyclic: {min_rad: -0.06, max_rad: 0.06}
  pedal: {min_rad: -0.4, max_rad: 0.4}             # hover needs ~0.2 rad
