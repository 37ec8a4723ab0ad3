// SPDX-License-Identifier: MIT
// Umbrella header: everything in cspace::cspace.
#pragma once

#include <cspace/bug.hpp>
#include <cspace/collision.hpp>
#include <cspace/error.hpp>
#include <cspace/exact.hpp>
#include <cspace/grid.hpp>
#include <cspace/minkowski.hpp>
#include <cspace/overlap.hpp>
#include <cspace/polygon.hpp>
#include <cspace/region.hpp>
#include <cspace/scene.hpp>
#include <cspace/scene_io.hpp>
#include <cspace/status.hpp>
#include <cspace/svg.hpp>
#include <cspace/version.hpp>
#include <cspace/navigation_mesh.hpp>
#include <cspace/shortest_path.hpp>
#include <cspace/visibility_graph.hpp>
