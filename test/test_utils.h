// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Shared test code, templated on the mesh type (and through it on the kernel), one header per job:
//  - exact_checker.h: an exact checker of the local Delaunay condition INDEPENDENT of the
//    package's predicates;
//  - mesh_loading.h: the test meshes and meshes built from soups;
//  - hand_built_meshes.h: small models from the paper's figures and the tests' cases;
//  - mesh_invariants.h: Euler characteristic, boundary cycles, components, area, exact per-plane
//    vector area.
//
// It does not include refine_to_delaunay_mesh.h (see refine_checks.h), so that the query and
// predicate tests build on their own.

#ifndef DELAUNAY_MESH_TEST_UTILS_H
#define DELAUNAY_MESH_TEST_UTILS_H

#include "exact_checker.h"
#include "hand_built_meshes.h"
#include "mesh_invariants.h"
#include "mesh_loading.h"

#endif // DELAUNAY_MESH_TEST_UTILS_H
