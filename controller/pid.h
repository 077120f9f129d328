// Discrete PID law sampled at a fixed period T_c (the actuator control alternative of [T 2.82]):
//
//   (C1) e_k = r_k - y_k
//   (C2) I_k = I_{k-1} + T_c e_k                        (integral, frozen when `hold_integral`)
//   (C3) D_k = (e_k - e_{k-1}) / T_c                    (backward difference)
//   (C4) v_k = clamp(K_P e_k + K_I I_k + K_D D_k, -v_max, v_max)
//
// A kernel on plain numbers: the controller element (issue 5) samples its sensors every T_c and
// holds v_k (zero-order hold) until the next sample.
#pragma once

namespace rubsim {

struct PidGains {
  double K_P = 0.0;   ///< proportional gain [output/input]
  double K_I = 0.0;   ///< integral gain [output/(input s)]
  double K_D = 0.0;   ///< derivative gain [output s/input]
  double v_max = 1e300;  ///< output limit [output]
  double T_c = 2e-4;  ///< sample period [s] (5 kHz on the rig [T 3.4])
};

struct PidState {
  double integral = 0.0;
  double e_prev = 0.0;
  bool started = false;
};

/// One sample of (C1)-(C4); with hold_integral the integral is not updated (the thesis switches
/// the integral part off in contact).
double pid_update(const PidGains& gains, double reference, double measurement, PidState& state,
                  bool hold_integral = false);

/// Throws std::invalid_argument naming the gain if T_c <= 0, v_max <= 0 or a gain is not finite.
void validate(const PidGains& gains, const char* owner);

}  // namespace rubsim
