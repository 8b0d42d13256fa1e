// A user project built against the installed acyclic package (find_package(acyclic)): loads
// the installed HRP-2 model and stairs scene, runs FK, a robot-vs-scene collision query and
// an equilibrium LP on the feet — one call into each main module.
#include <acyclic/equilibrium/static_equilibrium.hpp>
#include <acyclic/robot/kinematics.hpp>
#include <acyclic/robot/robot_description.hpp>
#include <acyclic/scene/robot_scene.hpp>
#include <acyclic/scene/scene_io.hpp>
#include <cstdio>
#include <string>

#ifndef CONSUMER_DATA_DIR
#error "CONSUMER_DATA_DIR must name the installed share/acyclic folder"
#endif

int main() {
  using namespace acyclic;
  const std::string data = CONSUMER_DATA_DIR;
  const RobotDescription hrp2 = loadRobotDescription(data + "/robots/hrp2/hrp2.yaml");
  RobotData kin(hrp2.model);
  forwardKinematics(hrp2.model, kin, hrp2.defaultConfiguration());
  const Vec3 com = centerOfMass(hrp2.model, kin);

  const Scene scene = loadScene(data + "/scenes/flat.yaml");
  RobotCollisionData geometry(hrp2.collision);
  geometry.update(hrp2.model, hrp2.collision, kin);
  SceneQueryData query;
  RobotSceneResult hit;
  collideRobot(scene, hrp2.collision, geometry, RobotSceneRequest{}, hit, query);

  ContactSet feet;
  for (const char* leg : {"rleg", "lleg"}) {
    const Limb& l = hrp2.limb(leg);
    Iso3 X = kin.X_WF[l.effectorFrame];
    X.translation() = X * l.effectorOffset;
    feet.addSurface(X, 0.5 * l.soleSize.x(), 0.5 * l.soleSize.y(), 0.5);
  }
  StaticEquilibrium lp(feet);
  EquilibriumRequest request;
  request.com = com;
  request.mass = hrp2.model.totalMass();
  const EquilibriumResult eq = lp.solve(request);

  std::printf("acyclic consumer: %s, %.2f kg, COM z %.3f m, feet touch the floor: %s, equilibrium: %s (r = %.1f N)\n",
              hrp2.name.c_str(), hrp2.model.totalMass(), com.z(), hit.collision ? "yes" : "no",
              eq.equilibrium ? "yes" : "no", eq.robustness);
  return (hrp2.model.nq() == 37 && eq.equilibrium) ? 0 : 1;
}
