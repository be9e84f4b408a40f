#pragma once
// Which motion a run shows (seed sections 3.2-3.3), from its inclination and marker angles:
//  * tumbling: the cell's long axis turns through 180 degrees after 180 degrees, and the marker
//    turns with it (rigid-body-like);
//  * swinging / tank-treading: the inclination oscillates about a mean while the marker goes
//    round the cell.
// Period and amplitude are reported once two periods have been seen.
#include <string>
#include <vector>

namespace rbcx::sim {

enum class Motion { undetermined, tumbling, swinging };
const char* name(Motion m);

struct Regime {
  Motion motion = Motion::undetermined;
  double period = 0;         // in t*: a half turn of the axis (tumbling) or one oscillation (swinging)
  double amplitude_deg = 0;  // swinging: half the peak-to-peak inclination over the last period
  double mean_deg = 0;       // swinging: mean inclination over the last period
};

// theta_deg in (-90, 90] (the axis has no sign), marker_deg in (-180, 180], at times t.
Regime classify(const std::vector<double>& t, const std::vector<double>& theta_deg,
                const std::vector<double>& marker_deg);

// Unwraps an angle series of the given period (180 for an axis, 360 for a point).
std::vector<double> unwrap(const std::vector<double>& a, double period);

}  // namespace rbcx::sim
