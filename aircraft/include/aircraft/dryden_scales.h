// MIL-F-8785C Dryden scale lengths and intensities as functions of altitude above ground.
// The fits are in feet (MIL-F-8785C Figs. 10, 11 and the Fig. 7 exceedance curves); they are
// evaluated in feet and returned in SI.
#pragma once

namespace b747::aircraft {

// Light, moderate and severe are the 1e-2, 1e-3 and 1e-5 probability-of-exceedance curves of
// MIL-F-8785C Fig. 7 above 2000 ft, and W20 = 15, 30, 45 kt below 1000 ft.
enum class TurbulenceIntensity { off, light, moderate, severe };

struct DrydenScales {
  double L_u_m = 0, L_v_m = 0, L_w_m = 0;              // MIL-F-8785C (not 1797) lengths
  double sigma_u_mps = 0, sigma_v_mps = 0, sigma_w_mps = 0;
};

// h_agl_m is clamped to [10 ft, 80000 ft]: below 10 ft L_w = h goes to zero, above the table
// ends. Below 1000 ft: low-altitude model; above 2000 ft: medium/high-altitude model; in
// between, L and sigma are linear in h between the two models' values at 1000 and 2000 ft.
DrydenScales dryden_scales(TurbulenceIntensity intensity, double h_agl_m);

// Standard deviation of the MIL-F-8785C roll gust p_g, from integrating its spectrum
// Phi_p(Omega) = (sigma_w^2 / L_w) 0.8 (pi L_w / (4 b))^(1/3) / (1 + (4 b Omega / pi)^2).
double dryden_sigma_p_radps(double sigma_w_mps, double L_w_m, double wingspan_m);

}  // namespace b747::aircraft
