// A fixture of the `layers_check_fails_on_violations` test, never compiled: the scenario (layer 4)
// includes a writer of report/ and the runner (layer 5).
#include "arclmi/report/gnuplot.hpp"
#include "arclmi/report/time_series_log.hpp"  // allowed: the log's type
#include "arclmi/runner/mission_runs.hpp"
