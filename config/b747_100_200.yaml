# Boeing 747-100/200 plant (b747::aircraft::AircraftParams).
#
# Every number cites its source as "§<section> [tag]" of the project's reference note
# b747-data.md (shared/reference; tags: [S] public NASA/FAA document, [T] digitised plot, [H]
# hobby/flight-sim value used as a labelled fallback, [D] derived by us from [S] data), the paper
# (Hallouzi & Verhaegen 2008, by section), or says "synthesised" and why. Model description and
# the choices behind the data: docs/aircraft-model.md. Degrees where a key says _deg; SI otherwise. Surface sign: trailing edge down positive
# (ailerons, elevators, stabiliser, flaps), panel up (spoilers), trailing edge left (rudders, as
# CR-2144 Appendix A: positive rudder gives a negative yawing moment).
name: Boeing 747-100/200, CR-2144 low-speed data

geometry:
  wing_area_m2: 510.97   # 5500 ft^2, CR-2144 Table IX-3 (§2.1 [S])
  span_m: 59.643         # 195.68 ft (§2.1 [S])
  mac_m: 8.324           # 27.31 ft (§2.1 [S])

# CR-2144 Table IX-3, FC1/FC2 column (§2.2 [S]): the weight the low-speed derivatives were
# computed at, with its own inertias (§12). Chosen for the paper's 980 m / 92.6 m/s condition too:
# see docs/aircraft-model.md "Trim at the paper's condition".
mass:
  mass_kg: 255841        # 564,032 lb (§2.2 [S])
  Ixx_kgm2: 1.9253e7     # 0.142e8 slug ft^2 (§2.2 [S])
  Iyy_kgm2: 4.3793e7     # 0.323e8 (§2.2 [S])
  Izz_kgm2: 6.1554e7     # 0.454e8 (§2.2 [S])
  Ixz_kgm2: 1.1796e6     # 870,050, positive product, body axes (§2.2 [S])
  cg_b_m: [0.0, 0.0, 0.0]  # CG at 25 % MAC = the aerodynamic reference (§2.1 [S])

aero:
  # CR-2144 FC2, power approach: flaps 20, gear up, SL, M 0.249 (Table IX-2, §3 [S]).
  # Lateral-directional derivatives in STABILITY axes at alpha_ref (§3, §6.2 [S]); the model
  # rotates them into body axes.
  approach:
    flap_deg: 20             # Fig. IX-1 (§2.3 [S])
    mach_ref: 0.249          # Table IX-3 (§2.3 [S])
    alpha_ref_deg: 5.70      # Table IX-3 (§2.3 [S])
    stabilizer_ref_deg: -2.1 # FC2 trim stabiliser with elevator 0 (§2.3 [S])
    CL: 1.11                 # §3 [S]
    CD: 0.102                # §3 [S]
    # Aerodynamic Cm at the published trim: it balances the thrust moment, thrust T with
    # T cos(alpha0 + 2.5 deg) = D on the 10 ft line: -CD/cos(8.2 deg) * 10/27.31 (§6.2 [D]).
    Cm: -0.0377
    CL_alpha: 5.70           # §3 [S]
    CD_alpha: 0.66           # §3 [S]
    Cm_alpha: -1.26          # §3 [S]
    CL_alphadot: -6.7        # CR-2144 sign, not Roskam's +6.7 (§3 note a [S])
    Cm_alphadot: -3.2        # §3 [S]
    CL_q: 5.4                # §3 [S]
    Cm_q: -20.8              # §3 [S]
    CL_M: -0.81              # §3 [S]
    Cm_M: 0.27               # §3 [S]
    CL_de: 0.338             # §3 [S]
    Cm_de: -1.34             # §3 [S]
    CY_beta: -0.96           # §3 [S]
    Cl_beta: -0.221          # §3 [S]
    Cn_beta: 0.150           # §3 [S]
    Cl_p: -0.45              # §3 [S]
    Cn_p: -0.121             # §3 [S]
    Cl_r: 0.101              # §3 [S]
    Cn_r: -0.30              # §3 [S]
    Cl_da: 0.0461            # per rad of delta_a = left - right inboard, outboard included (§3 note c [S])
    Cn_da: 0.0064            # §3 [S]
    CY_dr: 0.175             # §3 [S]
    Cl_dr: 0.007             # §3 [S]
    Cn_dr: -0.109            # §3 [S]
    # FC2 is flown at 1.4 V_s (Fig. IX-1, §2.3 [S]): CL_max = 1.4^2 * 1.11 (§12, [D]).
    CL_max: 2.18
    alpha_stall_deg: 18      # synthesised: no public 747 lift curve past the linear range (§12)
    post_stall_CL_fraction: 0.6  # synthesised post-stall plateau (no data, §12)

  # CR-2144 FC1, landing: flaps 30, gear down, SL, M 0.198 (Table IX-1, §3 [S]).
  landing:
    flap_deg: 30             # Fig. IX-1 (§2.3 [S])
    mach_ref: 0.198          # §2.3 [S]
    alpha_ref_deg: 8.50      # §2.3 [S]
    stabilizer_ref_deg: -2.1 # synthesised: CR-2144 gives no FC1 trim stabiliser; FC2's value
                             # is taken, which moves only the flaps-30 trim stabiliser, not modes
    CL: 1.76                 # §3 [S]
    CD: 0.263                # §3 [S]
    Cm: -0.0981              # -CD/cos(11.0 deg) * 10/27.31, as for FC2 (§6.2 recipe [D])
    CL_alpha: 5.67           # §3 [S]
    CD_alpha: 1.13           # §3 [S]
    Cm_alpha: -1.45          # §3 [S]
    CL_alphadot: -6.7        # §3 note a [S]
    Cm_alphadot: -3.3        # §3 [S]
    CL_q: 5.65               # §3 [S]
    Cm_q: -21.4              # §3 [S]
    CL_M: -1.1               # §3 [S]
    Cm_M: 0.36               # §3 [S]
    CL_de: 0.356             # AtiSim's 500 dpi re-read, not 0.396 (§3 note b [S])
    Cm_de: -1.40             # §3 [S]
    CY_beta: -1.08           # §3 [S]
    Cl_beta: -0.281          # §3 [S]
    Cn_beta: 0.184           # §3 [S]
    Cl_p: -0.502             # §3 [S]
    Cn_p: -0.222             # §3 [S]
    Cl_r: 0.195              # §3 [S]
    Cn_r: -0.36              # §3 [S]
    Cl_da: 0.053             # §3 [S]
    Cn_da: 0.0083            # §3 [S]
    CY_dr: 0.179             # §3 [S]
    Cl_dr: 0.0               # §3 [S]
    Cn_dr: -0.113            # §3 [S]
    # synthesised: FC1 assumed flown at 1.3 V_s (the usual landing reference speed; CR-2144
    # does not say), CL_max = 1.3^2 * 1.76; stall angle placed past where the lift line reaches it.
    CL_max: 2.97
    alpha_stall_deg: 23      # synthesised (see CL_max)
    post_stall_CL_fraction: 0.6  # synthesised (as approach)

  surfaces:
    # Inboard ailerons give 0.013 and outboard 0.033 of the flaps-20 Cl_da: flaps-up (outboard
    # locked) FC3 body value 0.0129 against FC2's 0.0455 (§8.3 [D]).
    aileron_inboard_share: 0.28
    # synthesised: the classic 747's lockout depends on flap position only (§8.1); the ramp to
    # full outboard authority over the first 5 deg of outer flap is our assumption.
    aileron_lockout_full_flap_deg: 5
    elevator_inboard_share: 0.46   # inboard : outboard = 46 : 54 (FG 747-400, §8.3 [H])
    elevator_inboard_y_m: 3.5      # synthesised: panel centroids on a ~11 m tail semi-span
    elevator_outboard_y_m: 8.0     # synthesised (as above); only asymmetric elevator uses them
    # synthesised: elevator effectiveness tau_e = 0.5 (chord ratio 25-30 %, §12 range 0.45-0.5):
    # Cm_ds = Cm_de / 0.5 = -2.68 per rad at FC2.
    stabilizer_elevator_tau: 0.5
    rudder_upper_force_share: 0.5  # synthesised: no upper/lower split found, 50/50 (§8.3, §12)
    rudder_upper_roll_share: 0.6   # synthesised: the upper rudder sits higher, more roll (§12)
    # synthesised: typical wide-body gear increment; JSBSim's generic file uses 0.011 (§11 [H]).
    gear_CD: 0.015
    # Panels #1..#12 from left outboard to right outboard; #5-#8 inboard (ground) panels, the
    # flight spoilers #1-#4 and #9-#12 (FG 747-400 layout, §8.2 [H]; the paper's Table 1 uses
    # Table A1 controls 5-8 and 13-16 = panels 1-4 and 9-12, which agrees).
    # synthesised (§12 recipe): stations on the 29.8 m semi-span; CL_per_rad -0.027 per panel so
    # that the 4 flight panels of one wing at 45 deg roll 0.77x as hard as full aileron (the
    # usual 0.5-1.0 ratio), each flight panel 0.008-0.011 per rad (FG's 0.005-0.015, §8.3 [H]);
    # CD_per_rad 0.004: all panels out give dCD 0.031 (synthesised).
    spoilers:
      - {y_m: -20.5, CL_per_rad: -0.027, CD_per_rad: 0.004}
      - {y_m: -18.5, CL_per_rad: -0.027, CD_per_rad: 0.004}
      - {y_m: -16.5, CL_per_rad: -0.027, CD_per_rad: 0.004}
      - {y_m: -14.5, CL_per_rad: -0.027, CD_per_rad: 0.004}
      - {y_m: -9.5, CL_per_rad: -0.027, CD_per_rad: 0.004}
      - {y_m: -6.5, CL_per_rad: -0.027, CD_per_rad: 0.004}
      - {y_m: 6.5, CL_per_rad: -0.027, CD_per_rad: 0.004}
      - {y_m: 9.5, CL_per_rad: -0.027, CD_per_rad: 0.004}
      - {y_m: 14.5, CL_per_rad: -0.027, CD_per_rad: 0.004}
      - {y_m: 16.5, CL_per_rad: -0.027, CD_per_rad: 0.004}
      - {y_m: 18.5, CL_per_rad: -0.027, CD_per_rad: 0.004}
      - {y_m: 20.5, CL_per_rad: -0.027, CD_per_rad: 0.004}

  # Where the build-up (linear data + stall shape) is still meaningful; outside it derivatives()
  # reports out_of_envelope. No source gives such bounds: each value is synthesised.
  envelope:
    alpha_min_deg: -10   # synthesised: 15.7 / 18.5 deg below the data's alpha_ref (5.7 / 8.5 deg), room for push-overs and gusts
    alpha_max_deg: 30    # synthesised: past the synthesised stall (18 / 23 deg), so the post-stall plateau is reachable
    beta_max_deg: 25     # synthesised: bounds how far the lateral data, linear in beta (§3), are stretched
    V_min_mps: 40        # synthesised: below the flaps-30 stall speed (52 m/s at SL, CL_max 2.97, FC1/FC2 mass), so a stall can be flown
    V_max_mps: 250       # synthesised: M 0.73 at SL, far past the data's M 0.2-0.25 (CL_M, Cm_M extrapolate); a numerical guard, not V_MO

engines:
  rated_thrust_N: 202400       # JT9D-7 takeoff 45,500 lbf, TCDS E20EA (§9.1 [S])
  idle_thrust_fraction: 0.05   # JSBSim generic IdleThrust (§9.3 [H])
  epr_idle: 1.0                # synthesised: EPR -> thrust map linear from idle to takeoff EPR
  epr_max: 1.5                 # synthesised: typical JT9D-class takeoff EPR (no public map)
  thrust_inclination_deg: 2.5  # CR-2144 thrust line xi (§2.3 [S])
  # synthesised (no JT9D transient data is public, §9.4): lag 1.0 s (§9.4 recommends 1-1.5 s)
  # and +0.11 EPR/s (21 %/s of rated thrust), the slowest round rate that meets 14 CFR 33.73(b),
  # flight idle -> 95 % rated in <= 5 s (§9.4 [S]): from this idle (EPR 1.0, 5 %) 4.98 s. The
  # rule is the only public constraint, and the JT9D was certified to it (docs/aircraft-model.md,
  # Engines). Spooling down 0.25 EPR/s, 2.3x the spool-up rate (synthesised after JSBSim's
  # turbine model, whose N1 spools down 2.4x faster, §9.4 [H]).
  time_constant_s: 1.0
  epr_rate_up_per_s: 0.11
  epr_rate_down_per_s: 0.25
  # JSBSim generic MilThrust lapse (§9.3 [H]); clamped outside the table.
  lapse_mach: [0.0, 0.2, 0.4]
  lapse_altitude_m: [0.0, 3048.0]
  lapse: [1.000, 0.934, 0.921,
          0.740, 0.697, 0.692]
  # Engines #1..#4, left outboard to right outboard. y: CR-114494 arms 69.4 / 39.6 ft (§9.2 [S]).
  # x: JSBSim engine stations against its CG (inner 331 in forward, outer 29 in aft, §9.2 [H]).
  # z: each engine placed on CR-2144's lumped thrust line, 10 ft below the CG at xi = 2.5 deg
  # (§2.3 [S], needed for the phugoid, §6.2): z = (3.048 m - x sin xi) / cos xi ([D]). The
  # CR-114494 revised vertical arms (8.3 / 3.1 ft, §9.2 [S]) are not used: the CR-2144 derivatives
  # were computed with the 10 ft line (docs/aircraft-model.md).
  # mass_kg: synthesised 5,000 kg for engine, nacelle and pylon (JT9D dry weight is not in
  # b747-data.md). separation_CL/CD: synthesised leading-edge and pylon damage of the wing at the
  # engine station (El Al 1862, ftc-anchors §1.1 [A]; no numbers published).
  mounts:
    - {position_b_m: [-0.74, -21.15, 3.083], mass_kg: 5000, separation_CL: -0.02, separation_CD: 0.005}
    - {position_b_m: [8.41, -12.07, 2.684], mass_kg: 5000, separation_CL: -0.02, separation_CD: 0.005}
    - {position_b_m: [8.41, 12.07, 2.684], mass_kg: 5000, separation_CL: -0.02, separation_CD: 0.005}
    - {position_b_m: [-0.74, 21.15, 3.083], mass_kg: 5000, separation_CL: -0.02, separation_CD: 0.005}

# Servos: first-order lag (time_constant_s, synthesised 0.05 s for the primary surfaces:
# the §12 range 0.05-0.1 s) with a rate limit, stops and a hinge-moment limit. Blowdown: above
# blowdown_onset_qbar_Pa the deflection the actuator can hold about the float position falls as
# onset/qbar (hinge moment linear in deflection and flow angle, §12 recipe; all synthesised, no
# public data, §8.2). float_gain: d(float position)/d(flow angle), synthesised typical
# -C_h_alpha/C_h_delta of an unbalanced surface (0.5; 0.25 at the tail for downwash).
servos:
  right_inner_aileron: &inner_aileron
    min_deg: -20               # ±20 deg (FG 747-400, §8.2 [H])
    max_deg: 20
    rate_deg_s: 42.5           # §8.2 [H]
    time_constant_s: 0.05      # synthesised (see above)
    blowdown_onset_qbar_Pa: 14600  # synthesised: ~300 KEAS, above the low-speed envelope
    float_flow: alpha
    float_gain: -0.5           # synthesised: floats trailing edge up at positive alpha
  left_inner_aileron: *inner_aileron
  right_outer_aileron: &outer_aileron
    min_deg: -25               # -25/+15 deg (FG 747-400, §8.2 [H])
    max_deg: 15
    rate_deg_s: 50             # §8.2 [H]
    time_constant_s: 0.05      # synthesised (as inner: the §12 range 0.05-0.1 s)
    blowdown_onset_qbar_Pa: 14600  # synthesised (as inner)
    float_flow: alpha
    float_gain: -0.5           # synthesised (as inner: floats trailing edge up at positive alpha)
  left_outer_aileron: *outer_aileron
  spoiler_01: &flight_spoiler
    min_deg: 0
    max_deg: 45                # flight spoilers 0-45 deg (FG 747-400, §8.2 [H])
    rate_deg_s: 75             # §8.2 [H]
    time_constant_s: 0.05
    blowdown_onset_qbar_Pa: 10130  # synthesised: full 45 deg held up to ~250 KEAS (§12 recipe)
    float_flow: none           # blown closed
    float_gain: 0
  spoiler_02: *flight_spoiler
  spoiler_03: *flight_spoiler
  spoiler_04: *flight_spoiler
  spoiler_05: &ground_spoiler
    min_deg: 0
    max_deg: 20                # inner/ground panels 0-20 deg (FG 747-400, §8.2 [H])
    rate_deg_s: 75             # §8.2 [H]
    time_constant_s: 0.05
    blowdown_onset_qbar_Pa: 10130  # synthesised (as flight spoilers)
    float_flow: none
    float_gain: 0
  spoiler_06: *ground_spoiler
  spoiler_07: *ground_spoiler
  spoiler_08: *ground_spoiler
  spoiler_09: *flight_spoiler
  spoiler_10: *flight_spoiler
  spoiler_11: *flight_spoiler
  spoiler_12: *flight_spoiler
  right_inner_elevator: &elevator
    min_deg: -20               # 0.35 rad (FG 747-200, §8.2 [H]); both ways, as the [H] signs are unclear
    max_deg: 20
    rate_deg_s: 37             # §8.2 [H]
    time_constant_s: 0.05
    blowdown_onset_qbar_Pa: 14600  # synthesised (as ailerons)
    float_flow: alpha
    float_gain: -0.25          # synthesised: tail alpha about half the wing's (downwash)
  left_inner_elevator: *elevator
  right_outer_elevator: *elevator
  left_outer_elevator: *elevator
  stabilizer:
    min_deg: -11               # about +4 to -11 deg, generic Boeing (§8.2 [H]); nose-up negative
    max_deg: 4
    rate_deg_s: 0.5            # the paper, Sec. V.B
    time_constant_s: 0.1       # synthesised: the rate limit governs
    float_flow: none           # screwjack-driven: no blowdown, no float
    float_gain: 0
  upper_rudder: &rudder
    min_deg: -25               # the paper's runaway stop, Sec. V.C ("minimum deflection -25 deg")
    # synthesised: symmetric with the paper's -25 deg; §8.2 [H] gives no single value (+-35 deg
    # FG 747-400, +-20 deg FG 747-200 and JSBSim).
    max_deg: 25
    rate_deg_s: 50             # the paper's runaway rate (Sec. V.C); FG 747-400 50 deg/s (§8.2 [H])
    time_constant_s: 0.05
    # synthesised: travel halves by ~250 KEAS (§12, a ratio-changer analogue); the stop is held
    # at the paper's 92.6 m/s / 980 m (qbar 4775 Pa) and pushed back as speed grows (Sec. V.C).
    blowdown_onset_qbar_Pa: 5065
    float_flow: beta
    float_gain: 0.5            # synthesised: trails with the sideslip (wind from the right: TE left)
  lower_rudder: *rudder
  outer_flaps: &flaps
    min_deg: 0                 # retracted; detents 1, 5, 10, 20, 25, 30 (FG 747-400, §8.2 [H])
    max_deg: 30                # the last detent (§8.2 [H]); CR-2144's landing set FC1 is flaps 30 (§2.3 [S])
    rate_deg_s: 0.42           # 5 deg per 12 s segment (FG 747-400 kinematic times, §8.2 [H])
    time_constant_s: 0.5       # synthesised
    float_flow: none           # flap load relief not modelled
    float_gain: 0
  inner_flaps: *flaps

gear:
  rate_per_s: 0.0833           # 12 s full travel (FG 747-200, §8.2 [H])
  time_constant_s: 0.5         # synthesised
