#include "actors/sim/world.h"

#include <box2d/box2d.h>
#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace lsnav::actors::sim {
namespace {

// Flags any contact between the robot and a wall.
class CollisionListener : public b2ContactListener {
 public:
  explicit CollisionListener(const b2Body* robot) : robot_(robot) {}
  void BeginContact(b2Contact* contact) override {
    if (contact->GetFixtureA()->GetBody() == robot_ || contact->GetFixtureB()->GetBody() == robot_) {
      collided_ = true;
    }
  }
  bool collided_ = false;

 private:
  const b2Body* robot_;
};

// Keeps the closest wall hit, skipping the robot.
class ClosestWall : public b2RayCastCallback {
 public:
  explicit ClosestWall(const b2Body* robot) : robot_(robot) {}
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (fixture->GetBody() == robot_) return -1;  // ignore and continue
    fraction_ = fraction;
    return fraction;  // clip the ray: only closer hits are reported from now on
  }
  float fraction_ = std::numeric_limits<float>::infinity();

 private:
  const b2Body* robot_;
};

}  // namespace

struct World::Physics {
  b2World world{b2Vec2(0, 0)};
  b2Body* robot = nullptr;
  std::unique_ptr<CollisionListener> listener;
};

World::World(const proto::SimulatorOptions& simulator, const proto::RobotOptions& robot,
             const MapGeometry& geometry)
    : simulator_(simulator), robot_(robot), physics_(std::make_unique<Physics>()) {
  b2BodyDef walls_def;
  b2Body* walls = physics_->world.CreateBody(&walls_def);
  for (const WallSegment& s : geometry.segments()) {
    b2EdgeShape edge;
    edge.SetTwoSided(b2Vec2(s.a.x(), s.a.y()), b2Vec2(s.b.x(), s.b.y()));
    walls->CreateFixture(&edge, 0.0f);
  }

  b2BodyDef robot_def;
  robot_def.type = b2_dynamicBody;
  physics_->robot = physics_->world.CreateBody(&robot_def);
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(robot.radius_m());
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.density = 1.0f;
  fixture.friction = 0.0f;
  physics_->robot->CreateFixture(&fixture);

  physics_->listener = std::make_unique<CollisionListener>(physics_->robot);
  physics_->world.SetContactListener(physics_->listener.get());
}

World::~World() = default;

void World::Reset(const common::Pose2& pose) {
  physics_->robot->SetTransform(b2Vec2(pose.x, pose.y), static_cast<float>(pose.theta));
  physics_->robot->SetLinearVelocity(b2Vec2(0, 0));
  physics_->robot->SetAngularVelocity(0);
  physics_->robot->SetAwake(true);
  physics_->listener->collided_ = false;
  linear_velocity_ = angular_velocity_ = 0;
  time_s_ = 0;
}

bool World::SetCommand(double linear_velocity, double angular_velocity, std::string* error) {
  if (std::abs(linear_velocity) > robot_.max_linear_velocity() + 1e-9) {
    *error = fmt::format("linear velocity {} m/s exceeds the robot's {} m/s", linear_velocity,
                         robot_.max_linear_velocity());
    return false;
  }
  if (std::abs(angular_velocity) > robot_.max_angular_velocity() + 1e-9) {
    *error = fmt::format("angular velocity {} rad/s exceeds the robot's {} rad/s",
                         angular_velocity, robot_.max_angular_velocity());
    return false;
  }
  linear_velocity_ = linear_velocity;
  angular_velocity_ = angular_velocity;
  return true;
}

void World::Advance() {
  const double dt = simulator_.scan_period_s() / simulator_.physics_substeps();
  b2Body* body = physics_->robot;
  for (int i = 0; i < simulator_.physics_substeps(); ++i) {
    const float heading = body->GetAngle();
    body->SetLinearVelocity(b2Vec2(linear_velocity_ * std::cos(heading),
                                   linear_velocity_ * std::sin(heading)));
    body->SetAngularVelocity(static_cast<float>(angular_velocity_));
    physics_->world.Step(static_cast<float>(dt), simulator_.velocity_iterations(),
                         simulator_.position_iterations());
  }
  time_s_ += simulator_.scan_period_s();
}

common::Pose2 World::pose() const {
  const b2Vec2 p = physics_->robot->GetPosition();
  return {p.x, p.y, common::NormalizeAngle(physics_->robot->GetAngle())};
}

bool World::collided() const { return physics_->listener->collided_; }

double World::time_s() const { return time_s_; }

void World::Box2DScan(const common::Pose2& pose, int num_rays, double max_range,
                      float* ranges) const {
  const b2Vec2 origin(pose.x, pose.y);
  for (int k = 0; k < num_rays; ++k) {
    const double angle = pose.theta + k * 2 * M_PI / num_rays;
    const b2Vec2 end(pose.x + max_range * std::cos(angle), pose.y + max_range * std::sin(angle));
    ClosestWall callback(physics_->robot);
    physics_->world.RayCast(&callback, origin, end);
    ranges[k] = std::isinf(callback.fraction_) ? callback.fraction_
                                               : static_cast<float>(callback.fraction_ * max_range);
  }
}

}  // namespace lsnav::actors::sim
