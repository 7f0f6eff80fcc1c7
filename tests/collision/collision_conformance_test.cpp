// Both collision plugins, loaded as a run loads them, pass the SDK's conformance suite;
// FCL also with meshes as triangle surfaces, and both with a padding of 0 given explicitly.
#include "plugin_worlds.h"

using refinery::testing::CollisionWorldConformance;

INSTANTIATE_TEST_SUITE_P(
    Plugins, CollisionWorldConformance,
    ::testing::Values(refinery::test::pluginParam("bullet"), refinery::test::pluginParam("fcl"),
                      refinery::test::pluginParam("fcl", "{mesh_as: mesh, padding: 0}", "fcl_bvh")),
    refinery::testing::CollisionWorldFactoryParam::name);
