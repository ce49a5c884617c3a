#pragma once
// "X rests on Y" from the objects' true geometry (docs/activities.md sensors): X's lowest point is
// within a tolerance of Y's upper surface, measured on the vertical line through X's centre.
#include <optional>

#include <relact/Shapes.h>

namespace relact::internal {

/// The lowest world z of the object's shape.
double bottomHeight(const ObjectInfo& object);

/// Where a vertical line through (x, y), coming from above, first enters the object's shape
/// (its upper surface there); nothing when the line misses the shape.
std::optional<double> surfaceHeightAt(const ObjectInfo& object, double x, double y);

/// X's centre lies over Y's footprint and X's bottom is within `tolerance` of Y's surface there.
bool restsOn(const ObjectInfo& x, const ObjectInfo& y, double tolerance);

}  // namespace relact::internal
