// The Box2D 2.4 engine: the high-fidelity reference, modelled on ARGoS's dynamics2d foot-bot.
// Robots are dynamic discs (with friction between them) in a top-down world with no gravity;
// walls are static edges. Each robot is tied to a kinematic control body by a friction joint of
// limited force and torque: each tick the control body gets the velocity of the robot's wheels
// (along the chord of the exact differential-drive arc, and the turn rate), and the joint pulls
// the robot toward it with at most the motors' force. A stopped robot's control body stands
// still, so the joint holds it against a push up to that force: robots cannot shove each other.
#include <box2d/b2_timer.h>
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>

#include "arena/physics.hpp"

namespace forage {
namespace {

class Box2dEngine final : public PhysicsEngine {
 public:
  Box2dEngine(const WorldConfig& c, const std::vector<RobotPose>& initial)
      : world_(b2Vec2(0.0f, 0.0f)),
        separation_(c.wheel_separation_m),
        dt_(c.dt_s()),
        wall_(static_cast<float>(c.arena_half_m - c.robot_radius_m)),
        velocity_iterations_(c.box2d_velocity_iterations),
        position_iterations_(c.box2d_position_iterations) {
    // No time-of-impact pass: a robot moves at most 1.6 cm a tick against its 8.5 cm radius,
    // so nothing can tunnel, and the pass was 4 % of a 30-robot step. It could change a step
    // only where a body would sink over 4 mm into a wall within it (the clamp below removes the
    // sinking between steps); no golden hash and no committed result changed without it.
    world_.SetContinuousPhysics(false);
    b2BodyDef wall_def;
    b2Body* walls = world_.CreateBody(&wall_def);
    const float h = static_cast<float>(c.arena_half_m);
    const b2Vec2 corners[4] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
    b2ChainShape loop;
    loop.CreateLoop(corners, 4);
    walls->CreateFixture(&loop, 0.0f);

    b2CircleShape disc;
    disc.m_radius = static_cast<float>(c.robot_radius_m);
    b2FixtureDef fixture;
    fixture.shape = &disc;
    fixture.density =
        static_cast<float>(c.robot_mass_kg / (kPi * c.robot_radius_m * c.robot_radius_m));
    fixture.friction = static_cast<float>(c.box2d_friction);
    fixture.restitution = 0.0f;
    bodies_.reserve(initial.size());
    controls_.reserve(initial.size());
    for (const RobotPose& p : initial) {
      b2BodyDef def;
      def.type = b2_dynamicBody;
      def.position.Set(static_cast<float>(p.position.x), static_cast<float>(p.position.y));
      def.angle = static_cast<float>(p.heading_rad);
      def.fixedRotation = false;
      def.linearDamping = def.angularDamping = static_cast<float>(c.box2d_damping_per_s);
      b2Body* body = world_.CreateBody(&def);
      body->CreateFixture(&fixture);
      bodies_.push_back(body);
      def.type = b2_kinematicBody;  // no fixture: it touches nothing
      def.linearDamping = def.angularDamping = 0.0f;
      b2Body* control = world_.CreateBody(&def);
      controls_.push_back(control);
      b2FrictionJointDef joint;
      joint.Initialize(control, body, body->GetPosition());
      joint.maxForce = static_cast<float>(c.box2d_max_force_n);
      joint.maxTorque = static_cast<float>(c.box2d_max_torque_nm);
      world_.CreateJoint(&joint);
    }
  }

  void step(std::vector<RobotPose>& poses, std::span<const WheelSpeeds> wheels,
            const NeighbourLists& /*near: Box2D has its own broad phase*/) override {
    // The control bodies are not moved onto their robots: a friction joint whose anchors sit at
    // both bodies' centres acts on their velocities alone (its lever arms are zero wherever the
    // bodies are), and a control body touches nothing. Placing them cost a sine and cosine each.
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      // The velocity that carries the body along the chord of this tick's arc, so that free
      // motion matches the exact differential-drive path at every tick.
      const RobotPose free = drive(poses[i], wheels[i], separation_, dt_);
      const Vec2 chord = (1.0 / dt_) * (free.position - poses[i].position);
      const double omega = (wheels[i].right_mps - wheels[i].left_mps) / separation_;
      controls_[i]->SetLinearVelocity(
          b2Vec2(static_cast<float>(chord.x), static_cast<float>(chord.y)));
      controls_[i]->SetAngularVelocity(static_cast<float>(omega));
    }
    world_.Step(static_cast<float>(dt_), velocity_iterations_, position_iterations_);
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      b2Vec2 p = bodies_[i]->GetPosition();
      // Box2D's soft contacts let a body pressed against a wall sink about a centimetre into it;
      // the walls of the arena are hard.
      if (std::abs(p.x) > wall_ || std::abs(p.y) > wall_) {
        p.x = std::clamp(p.x, -wall_, wall_);
        p.y = std::clamp(p.y, -wall_, wall_);
        bodies_[i]->SetTransform(p, bodies_[i]->GetAngle());
      }
      poses[i].position = {p.x, p.y};
      poses[i].heading_rad = wrap_angle(bodies_[i]->GetAngle());
      poses[i].facing = unit(poses[i].heading_rad);
    }
  }

 private:
  b2World world_;
  std::vector<b2Body*> bodies_;
  std::vector<b2Body*> controls_;  // each robot's kinematic control body
  double separation_;
  double dt_;
  float wall_;
  int velocity_iterations_;
  int position_iterations_;
};

}  // namespace

std::unique_ptr<PhysicsEngine> make_box2d_engine(const WorldConfig& config,
                                                 const std::vector<RobotPose>& initial) {
  return std::make_unique<Box2dEngine>(config, initial);
}

}  // namespace forage

// Box2D 2.4 times every step and every island with gettimeofday, for a profile (b2World::
// GetProfile) that forage never reads: a third of a 6-robot Box2D step, 8 % of a 30-robot one.
// The library has no switch for it, so the executable defines b2Timer's three functions itself
// and the dynamic linker binds Box2D's calls to these (an executable's definitions come before a
// shared library's); the profile then reads zero, and nothing else changes. They are in this
// file because it is always linked with the engine (a file of their own in the static library
// would never be pulled in). Tested by Box2dEngine.StepTimersAreOff.
b2Timer::b2Timer() {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const {
  return 0.0f;
}
