#pragma once
// Tests run scenarios with run_stepped(); it lives in runner.h.
#include "hil/scenario/runner.h"
