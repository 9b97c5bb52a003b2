// The rotors' speed governor from ESC telemetry: an open-loop ESC reaches a share of the speed it
// is commanded that falls with the battery's voltage (and differs between ESCs). The governor runs
// a first-order model of each rotor (tau_m of Eq. 12) on the commands sent, compares the measured
// speed with it, and averages the ratio over about a second; the rate controller divides its
// commands by that ratio, so each rotor reaches the speed the mixer asked for (as PX4's thrust
// scaling by the battery voltage, MC_BAT_SCALE_EN, from the speed itself).
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

namespace flyaware {

struct SpeedGovernorParams {
  bool enabled = true;              ///< false: the scale stays 1
  double time_constant_s = 0.0294;  ///< tau_m of the rotor model (control.yaml plant)
  double averaging_s = 1.0;         ///< time constant of the ratio's average [s]
  double min_speed_rad_s = 300.0;   ///< below this modelled speed a ratio is not taken
  double max_correction = 0.25;     ///< the scale stays within 1 +- this
  std::string validate() const;
};

class SpeedGovernor {
 public:
  explicit SpeedGovernor(const SpeedGovernorParams& p = {}) : p_(p) {}
  /// A command sent at t_ns (in stamp order; non-finite or out-of-order ones are refused).
  bool command(std::int64_t t_ns, const std::array<double, 4>& speed_rad_s);
  /// The measured speeds at t_ns against the model's at that stamp (a stamp the model has
  /// passed, within the last commands); false if it has none or the input is not finite.
  bool telemetry(std::int64_t t_ns, const std::array<double, 4>& speed_rad_s);
  /// Measured over modelled speed per rotor, averaged (1 until a ratio has been taken).
  const std::array<double, 4>& scale() const { return scale_; }
  /// The speed each rotor turns at t_ns by the model, from the last command (sent at most
  /// max_age_s before t_ns, at or before it) times the learned scale: what the ESC telemetry
  /// would read, for when it is lost. Empty without such a command.
  std::optional<std::array<double, 4>> expectedSpeed(std::int64_t t_ns, double max_age_s) const;
  /// The mixer's speeds divided by each rotor's scale, within [min, max]: what to command so each
  /// rotor reaches the mixer's speed. A scale outside 1 +- max_correction (the governor's bound)
  /// or not finite leaves its rotor as the mixer set it.
  static std::array<double, 4> apply(const std::array<double, 4>& speed_rad_s,
                                     const std::array<double, 4>& scale, double min_speed_rad_s,
                                     double max_speed_rad_s,
                                     double max_correction = SpeedGovernorParams{}.max_correction);

 private:
  struct Modelled {
    std::int64_t t_ns;
    std::array<double, 4> speed;
  };
  SpeedGovernorParams p_;
  std::deque<Modelled> model_;  ///< the model's speed at each command's stamp, before it acts
  std::array<double, 4> last_cmd_{}, speed_{};
  std::int64_t last_cmd_ns_ = 0, last_telemetry_ns_ = 0;
  bool have_cmd_ = false;
  std::array<double, 4> scale_{1.0, 1.0, 1.0, 1.0};
};

}  // namespace flyaware
