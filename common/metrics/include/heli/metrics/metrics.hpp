#pragma once
// Convenience umbrella header for heli_metrics.
#include "heli/metrics/statistics.hpp"
#include "heli/metrics/step_metrics.hpp"
