#pragma once
#include "bench/stats.h"
