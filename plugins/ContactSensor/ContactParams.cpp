#include "ContactParams.h"

namespace relact::internal {

ContactParams readContactParams(const ActivityS& a, const std::vector<std::string>& links,
                                const std::vector<std::string>& objects) {
  a.checkParams({{"links", ParamType::String}, {"objects", ParamType::String}});
  ContactParams p;
  p.links = a.namesParam("links", links, "a robot link");
  p.objects = a.namesParam("objects", objects, "a world object");
  return p;
}

}  // namespace relact::internal
