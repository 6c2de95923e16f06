// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Adversarial geometry (adversarial_checks.h) on Surface_mesh with Epeck; the same inputs run with
// the other kernel in test_adversarial_sm_epick.cpp.

#include "adversarial_checks.h"

#include <CGAL/Surface_mesh.h>

typedef dmt::Epeck K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
static const std::string TAG = "SM/Epeck";
namespace A = dmt::adversarial;

TEST_CASE("adversarial SM/Epeck: needles and caps", "[adversarial][sm][epeck]") { A::needles_and_caps<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epeck: nearly coplanar neighbours", "[adversarial][sm][epeck]") { A::nearly_coplanar<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epeck: long thin strip", "[adversarial][sm][epeck]") { A::long_thin_strip<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epeck: scales 1e-7 and 1e5 + 1e6", "[adversarial][sm][epeck]") { A::extreme_scales<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epeck: valence 1200", "[adversarial][sm][epeck]") { A::high_valence<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epeck: 180 components", "[adversarial][sm][epeck]") { A::components<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epeck: genus 6", "[adversarial][sm][epeck]") { A::high_genus<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epeck: already Delaunay, nothing changes", "[adversarial][sm][epeck]") { A::already_delaunay<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epeck: planar everywhere, flips only", "[adversarial][sm][epeck]") { A::planar_everywhere<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epeck: a zigzag double cone (120 sectors) finishes with the default rule", "[adversarial][termination][sm][epeck]") { A::cascade_finishes<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epeck: the split cap stops the paper's rule on a cascade, input restored", "[adversarial][split-limit][sm][epeck]") { A::split_cap_on_an_exploding_mesh<Mesh>(TAG); }
