#include "isolation/WireFormat.h"

namespace relact::internal {

namespace {
enum class ParamKind : std::uint8_t { Number, Array, String, Boolean };
}

void WireWriter::string(const std::string& s) {
  pod<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
  bytes_.append(s);
}

void WireWriter::strings(const std::vector<std::string>& list) {
  pod<std::uint32_t>(static_cast<std::uint32_t>(list.size()));
  for (const std::string& s : list) string(s);
}

void WireWriter::vector(const Eigen::VectorXd& v) {
  pod<std::uint32_t>(static_cast<std::uint32_t>(v.size()));
  bytes_.append(reinterpret_cast<const char*>(v.data()), sizeof(double) * v.size());
}

void WireWriter::isometry(const Eigen::Isometry3d& pose) {
  bytes_.append(reinterpret_cast<const char*>(pose.matrix().data()), sizeof(double) * 16);
}

void WireWriter::params(const Params& params) {
  pod<std::uint32_t>(static_cast<std::uint32_t>(params.size()));
  for (const auto& [key, value] : params.values()) {
    string(key);
    if (const double* d = std::get_if<double>(&value)) {
      pod(ParamKind::Number);
      pod(*d);
    } else if (const auto* a = std::get_if<std::vector<double>>(&value)) {
      pod(ParamKind::Array);
      vector(Eigen::Map<const Eigen::VectorXd>(a->data(), static_cast<Eigen::Index>(a->size())));
    } else if (const auto* s = std::get_if<std::string>(&value)) {
      pod(ParamKind::String);
      string(*s);
    } else {
      pod(ParamKind::Boolean);
      boolean(std::get<bool>(value));
    }
  }
}

void WireWriter::outcome(const Outcome& outcome) {
  boolean(outcome.ok);
  pod<std::int32_t>(outcome.state);
  string(outcome.message);
}

void WireWriter::robotState(const RobotState& state) {
  pod(state.time);
  vector(state.q);
  vector(state.qdot);
  vector(state.tau);
}

void WireWriter::object(const ObjectInfo& object) {
  string(object.name);
  pod(object.shape.type);
  pod(object.shape.size.x());
  pod(object.shape.size.y());
  pod(object.shape.size.z());
  pod(object.shape.radius);
  pod(object.shape.length);
  isometry(object.pose);
  boolean(object.fixed);
  boolean(object.collide);
}

void WireWriter::objects(const std::vector<ObjectInfo>& objects) {
  pod<std::uint32_t>(static_cast<std::uint32_t>(objects.size()));
  for (const ObjectInfo& o : objects) object(o);
}

void WireWriter::contacts(const std::vector<ContactInfo>& contacts) {
  pod<std::uint32_t>(static_cast<std::uint32_t>(contacts.size()));
  for (const ContactInfo& c : contacts) {
    string(c.bodyA);
    string(c.bodyB);
    pod(c.depth);
    for (int i = 0; i < 3; ++i) pod(c.point[i]);
  }
}

void WireWriter::model(const KinematicModel& model) {
  strings(model.linkNames());
  pod<std::uint32_t>(static_cast<std::uint32_t>(model.joints().size()));
  for (const KinematicJoint& j : model.joints()) {
    string(j.name);
    pod(j.type);
    pod(j.parentLink);
    pod(j.childLink);
    isometry(j.origin);
    pod(j.axis.x());
    pod(j.axis.y());
    pod(j.axis.z());
    pod(j.lower);
    pod(j.upper);
    pod(j.velocity);
    pod(j.effort);
  }
  pod<std::uint32_t>(static_cast<std::uint32_t>(model.collisionBodies().size()));
  for (const CollisionBody& b : model.collisionBodies()) {
    pod(b.link);
    for (const Eigen::Vector3d* p : {&b.a, &b.b})
      for (int i = 0; i < 3; ++i) pod((*p)[i]);
    pod(b.radius);
  }
  isometry(model.basePose());
  // Link frames come with the links; the aliases (endeff) follow.
  std::vector<const KinematicFrame*> aliases;
  for (int id = 0; id < model.frameCount(); ++id)
    if (id >= static_cast<int>(model.linkNames().size())) aliases.push_back(&model.frame(id));
  pod<std::uint32_t>(static_cast<std::uint32_t>(aliases.size()));
  for (const KinematicFrame* f : aliases) {
    string(f->name);
    pod(f->link);
    isometry(f->offset);
  }
}

const char* WireReader::take(std::size_t n) {
  if (at_ + n > size_) throw std::runtime_error("relact-worker: a message was cut short");
  const char* p = data_ + at_;
  at_ += n;
  return p;
}

std::string WireReader::string() {
  auto n = pod<std::uint32_t>();
  return std::string(take(n), n);
}

std::vector<std::string> WireReader::strings() {
  auto n = pod<std::uint32_t>();
  std::vector<std::string> out;
  out.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) out.push_back(string());
  return out;
}

Eigen::VectorXd WireReader::vector() {
  auto n = pod<std::uint32_t>();
  Eigen::VectorXd v(n);
  if (n) std::memcpy(v.data(), take(sizeof(double) * n), sizeof(double) * n);
  return v;
}

Eigen::Isometry3d WireReader::isometry() {
  Eigen::Isometry3d pose;
  std::memcpy(pose.matrix().data(), take(sizeof(double) * 16), sizeof(double) * 16);
  return pose;
}

Params WireReader::params() {
  Params out;
  auto n = pod<std::uint32_t>();
  for (std::uint32_t i = 0; i < n; ++i) {
    std::string key = string();
    switch (pod<ParamKind>()) {
      case ParamKind::Number:
        out.set(key, pod<double>());
        break;
      case ParamKind::Array: {
        Eigen::VectorXd v = vector();
        out.set(key, std::vector<double>(v.data(), v.data() + v.size()));
        break;
      }
      case ParamKind::String:
        out.set(key, string());
        break;
      case ParamKind::Boolean:
        out.set(key, boolean());
        break;
    }
  }
  return out;
}

Outcome WireReader::outcome() {
  Outcome o;
  o.ok = boolean();
  o.state = pod<std::int32_t>();
  o.message = string();
  return o;
}

RobotState WireReader::robotState() {
  RobotState s;
  s.time = pod<double>();
  s.q = vector();
  s.qdot = vector();
  s.tau = vector();
  return s;
}

void WireReader::vectorInto(Eigen::VectorXd& v) {
  auto n = pod<std::uint32_t>();
  if (v.size() != static_cast<Eigen::Index>(n)) v.resize(n);
  if (n) std::memcpy(v.data(), take(sizeof(double) * n), sizeof(double) * n);
}

void WireReader::robotStateInto(RobotState& state) {
  state.time = pod<double>();
  vectorInto(state.q);
  vectorInto(state.qdot);
  vectorInto(state.tau);
}

ObjectInfo WireReader::object() {
  ObjectInfo o;
  o.name = string();
  o.shape.type = pod<ShapeType>();
  for (int i = 0; i < 3; ++i) o.shape.size[i] = pod<double>();
  o.shape.radius = pod<double>();
  o.shape.length = pod<double>();
  o.pose = isometry();
  o.fixed = boolean();
  o.collide = boolean();
  return o;
}

std::vector<ObjectInfo> WireReader::objects() {
  auto n = pod<std::uint32_t>();
  std::vector<ObjectInfo> out;
  for (std::uint32_t i = 0; i < n; ++i) out.push_back(object());
  return out;
}

std::vector<ContactInfo> WireReader::contacts() {
  auto n = pod<std::uint32_t>();
  std::vector<ContactInfo> out;
  for (std::uint32_t i = 0; i < n; ++i) {
    ContactInfo c;
    c.bodyA = string();
    c.bodyB = string();
    c.depth = pod<double>();
    for (int i = 0; i < 3; ++i) c.point[i] = pod<double>();
    out.push_back(c);
  }
  return out;
}

KinematicModel WireReader::model() {
  std::vector<std::string> links = strings();
  std::vector<KinematicJoint> joints(pod<std::uint32_t>());
  for (KinematicJoint& j : joints) {
    j.name = string();
    j.type = pod<JointType>();
    j.parentLink = pod<int>();
    j.childLink = pod<int>();
    j.origin = isometry();
    for (int i = 0; i < 3; ++i) j.axis[i] = pod<double>();
    j.lower = pod<double>();
    j.upper = pod<double>();
    j.velocity = pod<double>();
    j.effort = pod<double>();
  }
  std::vector<CollisionBody> bodies(pod<std::uint32_t>());
  for (CollisionBody& b : bodies) {
    b.link = pod<int>();
    for (Eigen::Vector3d* p : {&b.a, &b.b})
      for (int i = 0; i < 3; ++i) (*p)[i] = pod<double>();
    b.radius = pod<double>();
  }
  Eigen::Isometry3d base = isometry();
  KinematicModel model(std::move(links), std::move(joints), std::move(bodies), base);
  auto aliases = pod<std::uint32_t>();
  for (std::uint32_t i = 0; i < aliases; ++i) {
    std::string name = string();
    int link = pod<int>();
    model.addFrame(name, link, isometry());
  }
  return model;
}

}  // namespace relact::internal
