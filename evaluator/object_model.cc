#include "evaluator/object_model.h"
