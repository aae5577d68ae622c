// Simbody links and integrates. This file is C++17: Simbody 3.7's index types have
// operator==(int) overloads that C++20's reversed comparisons make ambiguous, so code
// that includes Simbody headers (robot_sim's .cc files) builds as C++17, and robot_sim's
// public headers must not include them.
#include <Simbody.h>

#include <gtest/gtest.h>

namespace {

TEST(SimbodyToolchainTest, SimbodyPendulumSwings) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::Gravity gravity(forces, matter, -SimTK::YAxis, 9.81);
  const SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::Inertia(1)));
  SimTK::MobilizedBody::Pin pendulum(matter.Ground(), SimTK::Transform(SimTK::Vec3(0)), body,
                                     SimTK::Transform(SimTK::Vec3(0, 1, 0)));
  SimTK::State state = system.realizeTopology();
  pendulum.setOneQ(state, 0, 0.5);
  SimTK::RungeKuttaMersonIntegrator integrator(system);
  SimTK::TimeStepper stepper(system, integrator);
  stepper.initialize(state);
  stepper.stepTo(0.5);
  EXPECT_LT(pendulum.getOneQ(stepper.getState(), 0), 0.5) << "gravity must pull it back";
}

}  // namespace
