#pragma once
// Which motion a run shows (seed sections 3.2-3.3), measured as experiments measure it: from the
// long axis's inclination, a membrane marker's angle and D over time.
//  * tumbling: the long axis turns through 180 degrees and more, the marker with it (rigid-body
//    like); its period is a 360 degree turn of the axis (Jeffery's T);
//  * tank-treading: the axis stays inclined while the marker goes round the membrane;
//  * swinging: tank-treading whose inclination (and D) oscillates, for an RBC at twice the
//    tank-treading frequency (Abkarian et al. 2007); its period is the inclination's;
//  * undetermined: the run is too short to tell, and `needs_t` says about how much longer it must
//    run (t*), `why` what is missing.
#include <string>
#include <vector>

namespace rbcx::sim {

enum class Motion { undetermined, tumbling, swinging, tank_treading };
const char* name(Motion m);

// Fixed rules of the classifier (no fitted numbers): an inclination whose oscillation (sqrt 2
// times its standard deviation, a sine's amplitude) is below this is steady (tank-treading); the section ellipse of a meshed cell
// rotating rigidly wobbles by ~0.1 degree, an RBC swings by degrees (Fischer 2007: 5-20 peak to peak).
constexpr double steady_amplitude_deg = 0.5;

// One period of the motion as the classifier measured it, in time order: tumbling, each whole
// 360 degree turn of the axis, counted back from the run's end over the whole run (the first
// turns are the transient's: a user drops them); swinging, each oscillation of the inclination
// (between upward crossings of its mean) in the window the swing is measured on, the last
// tank-treading period or the second half; tank-treading, each whole turn of the marker round
// the membrane, counted back from the end over the whole run. Experiments report such numbers
// period by period; their spread is the measurement's own scatter (the seed's orientation
// claim, issue 15).
struct Cycle {
  double t_start = 0, period = 0;     // t*
  double D_mean = 0, D_amplitude = 0;  // time-weighted mean and half peak-to-peak of D within it
  double inclination_amplitude_deg = 0;  // half peak-to-peak inclination within it (not tumbling)
};

struct Regime {
  Motion motion = Motion::undetermined;
  double period = 0;                // t*: tumbling, a 360 degree turn of the axis; swinging, one oscillation
  double amplitude_deg = 0;         // swinging: half the peak-to-peak inclination, mean over its periods
  double mean_deg = 0;              // tank-treading, swinging: mean inclination in (-90, 90]
  double tank_treading_period = 0;  // t* for the marker once round the membrane (0 if not seen)
  double D_mean = 0, D_amplitude = 0;  // over the periods measured (half peak-to-peak)
  double needs_t = 0;               // undetermined: about how much longer the run must go (t*); -1: unknown
  std::string why;                  // undetermined: what is not yet seen
  double since_t = 0;               // t* the samples classified start from (the last change of the dynamics)
  std::vector<Cycle> cycles;        // every whole period measured (none when undetermined)
};

// theta_deg in (-90, 90] (the axis has no sign), marker_deg in (-180, 180], D at times t.
Regime classify(const std::vector<double>& t, const std::vector<double>& theta_deg,
                const std::vector<double>& marker_deg, const std::vector<double>& D);

// One line for a summary or the panel, e.g. "swinging, period 14 t*, inclination 17.0 +- 2.0 deg, ...".
std::string describe(const Regime& r);

// The cycles' spread: how many; their periods' and D amplitudes' least, greatest, mean and
// sample standard deviation (NaN with fewer than two cycles; all NaN with none).
struct CycleSpread {
  std::size_t count = 0;
  double period_min, period_max, period_mean, period_sd;
  double D_amplitude_min, D_amplitude_max, D_amplitude_mean, D_amplitude_sd;
};
CycleSpread spread(const std::vector<Cycle>& cycles);

// The cycles' spread for a summary, e.g. "4 cycles: period 15.9-16.1 t* (mean 16), D amplitude
// 0.0219-0.0248 (mean 0.0235)"; empty without cycles.
std::string describe_cycles(const Regime& r);

// Unwraps an angle series of the given period (180 for an axis, 360 for a point).
std::vector<double> unwrap(const std::vector<double>& a, double period);

}  // namespace rbcx::sim
