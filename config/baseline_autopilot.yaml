# The conventional (baseline) autopilot: docs/baseline-autopilot.md. Read into
# b747::control::BaselineParams (control/include/control/baseline_params.h).
#
# Designed on the 747 linearised at the paper's condition (980 m, 92.6 m/s, flaps 20, CR-2144 FC2
# mass 255,841 kg; trim alpha 4.9 deg, EPR 1.148), discretised at the autopilot's 10 Hz. Control
# derivatives there, per rad of the grouped command (from aircraft::linearize):
#   q' / elevator -0.619 1/s^2;  p' / aileron +0.688 (the four right flight spoilers +0.240);
#   r' / rudder -0.253;  u' / EPR +5.13 m/s^2;  q' / EPR +0.092 1/s^2 (thrust line below the CG).
# Bare-airframe modes: short period 0.93 rad/s zeta 0.61, phugoid 0.12 / 0.03, Dutch roll
# 0.76 / 0.095, roll tau 0.81 s, spiral tau 22 s.
# Margins with each loop broken at its actuator, the others closed (tests/app/baseline_linear_test.cpp):
# elevator 16.1 dB / 60.8 deg, aileron 20.7 dB / 55.9 deg, rudder 28.4 dB / 107.5 deg,
# EPR 38.1 dB / 71.4 deg.
pitch:
  # Altitude select: 0.1 m/s per m, a 10 s exponential capture, which starts a 9 m/s capture
  # 90 m out; the +50 m step is captured without overshoot (tests).
  altitude_gain_per_s: 0.1
  climb_rate_max_mps: 8            # ~1600 ft/min at 92.6 m/s: gamma 5 deg, within climb EPR
  # 9 m/s (gamma -5.6 deg, ~1800 ft/min): the 880 m descent of the paper takes ~100 s; it is
  # steeper than the flaps-20 idle glide, so the speed rises (the paper's SPC does too).
  descent_rate_max_mps: 9
  vertical_accel_max_mps2: 0.6     # 0.06 g: the descent is entered over 15 s, no elevator spike
  # Vertical speed -> pitch: 0.02 rad per m/s (1.15 deg per m/s). Highest value that keeps the
  # elevator loop's phase margin above 45 deg (0.025 drops it to 42 deg).
  vertical_speed_kp_rad_per_mps: 0.02
  # Integral trims what the feedforwards miss (speed-dependent trim pitch); zero at 0.06 rad/s,
  # a decade below the vertical-speed loop. Must be > 0: it also carries the engage pitch.
  vertical_speed_ki_rad_per_m: 0.0012
  flight_path_feedforward: 1.0     # theta += h_dot_cmd / V: the path angle, exactly
  # Steady turn at bank phi needs n = 1/cos(phi): delta alpha = (n-1) CL/CL_alpha = 0.18 (n-1);
  # 0.3 also covers the nose-up pitch rate of the turn that the q feedback opposes.
  turn_pitch_gain: 0.3
  theta_min_deg: -10               # pitch command limits: passenger-transport autopilot range
  theta_max_deg: 15
  # Pitch attitude inner loop: 2 deg elevator per deg (stiffness 2 x 0.619 = 1.24 1/s^2 on top of
  # the short period's 0.86), 2.5 s of pitch-rate damping; crossover 1.27 rad/s.
  theta_kp: 2.0
  theta_ki_per_s: 0.3              # removes the elevator trim change with speed in ~10 s
  pitch_rate_gain_s: 2.5
  # The thrust line passes 3 m below the CG: q'/EPR / -(q'/elevator) = 0.092 / 0.619.
  thrust_pitch_compensation_rad: 0.15
  elevator_min_deg: -20            # the elevator stops (config/b747_100_200.yaml)
  elevator_max_deg: 20
roll:
  # Heading select: 1 deg of bank per deg of heading error; turn rate g tan(phi) / V gives a
  # 9.4 s heading time constant, saturating at 25 deg of bank beyond 25 deg of error.
  heading_kp: 1.0
  bank_max_deg: 25                 # the usual transport autopilot bank limit
  bank_rate_max_deg_s: 3           # roll-in over ~8 s: little sideslip, no spoiler slamming
  # Bank loop on p'/aileron = 0.688 and roll damping 1.095 1/s: 2 rad/rad and 0.8 s of roll-rate
  # damping place the bank poles at 1.17 rad/s, zeta 0.70 (roll-mode approximation
  # phi/aileron = 0.688 / (s (s + 1.095))).
  phi_kp: 2.0
  phi_ki_per_s: 0.1                # holds a steady aileron (asymmetry) without a bank offset
  roll_rate_gain_s: 0.8
  aileron_max_deg: 20              # the inner ailerons' stops; the outer ones stop at 15 down
  # Flight spoilers of the down-going wing assist beyond 5 deg of aileron, full 45 deg at full
  # aileron: gearing 45 / (20 - 5) = 3. Out of the small-signal loop (deadband).
  spoiler_deadband_deg: 5
  spoiler_gearing: 3
  spoiler_max_deg: 45
yaw:
  # Yaw damper: r'/rudder -0.253 x 1.5 s adds -0.38 1/s to the bare airframe's Nr of -0.23 at
  # the Dutch roll frequency (the bare Dutch roll has zeta 0.095).
  yaw_rate_gain_s: 1.5
  washout_tau_s: 3                 # passes the 8 s Dutch roll period, removes a turn's steady r
  # Turn coordination: 1 deg rudder per deg of sideslip; keeps |beta| < 2 deg in a 25 deg-bank
  # roll-in (tests) without chasing the gust sideslip too hard.
  sideslip_gain: 1.0
  rudder_max_deg: 25               # the rudder stops (blowdown limits it further with speed)
speed:
  # Autothrottle: u'/EPR = 5.13 m/s^2, so 0.05 EPR per m/s crosses over at 0.22 rad/s, well
  # above the phugoid; the drag curve is flat here (flaps 20, near minimum-drag speed), so the
  # loop is nearly type 2 and its integral is kept small against overshoot.
  kp_per_mps: 0.05
  ki_per_m: 0.0007
  epr_min: 1.0                     # idle (config/b747_100_200.yaml engines.epr_idle)
  epr_max: 1.5                     # takeoff EPR (engines.epr_max)
rates:
  # Body rates from the Euler angle rates: s / (0.2 s + 1) passes the short period and Dutch roll
  # with ~10 deg lag at 1 rad/s; the Table 2 attitude noise (1.7e-4 deg) is negligible after it.
  attitude_tau_s: 0.2
  # Vertical speed from h: 0.5 s keeps the 0.1 m altitude noise below 0.2 m/s rms.
  altitude_tau_s: 0.5
