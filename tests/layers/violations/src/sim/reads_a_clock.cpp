// A fixture of the `layers_check_fails_on_violations` test, never compiled: a clock on the flight
// path (a steady_clock in a comment is allowed).
#include <chrono>
double Now() { return std::chrono::steady_clock::now().time_since_epoch().count(); }
