# Two-way coupling between the fluid and Bullet rigid bodies.
add_library(coupling
  src/BodySampling.cpp
  src/BulletConversions.cpp
  src/FluidBodyCoupling.cpp
  src/RigidBodyWorld.cpp
  src/ShapeMesh.cpp
)
target_include_directories(coupling PUBLIC include)
target_link_libraries(coupling PUBLIC sph PkgConfig::BULLET)
