#pragma once
#include "evaluator/evaluate.h"
