#pragma once
// The whole relact SDK in one header.
#include "relact/Activity.h"
#include "relact/ActivityContext.h"
#include "relact/ActivityException.h"
#include "relact/ActivityS.h"
#include "relact/KinematicModel.h"
#include "relact/OwnedFacts.h"
#include "relact/Params.h"
#include "relact/Registration.h"
#include "relact/Shapes.h"
#include "relact/State.h"
#include "relact/ThreadedActivity.h"
#include "relact/World.h"
