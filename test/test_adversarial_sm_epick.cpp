// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Adversarial geometry (adversarial_checks.h) on Surface_mesh with Epick; the same inputs run with
// the other kernel in test_adversarial_sm_epeck.cpp.

#include "adversarial_checks.h"

#include <CGAL/Surface_mesh.h>

typedef dmt::Epick K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
static const std::string TAG = "SM/Epick";
namespace A = dmt::adversarial;

TEST_CASE("adversarial SM/Epick: needles and caps", "[adversarial][sm][epick]") { A::needles_and_caps<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epick: nearly coplanar neighbours", "[adversarial][sm][epick]") { A::nearly_coplanar<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epick: long thin strip", "[adversarial][sm][epick]") { A::long_thin_strip<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epick: scales 1e-7 and 1e5 + 1e6", "[adversarial][sm][epick]") { A::extreme_scales<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epick: valence 1200", "[adversarial][sm][epick]") { A::high_valence<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epick: 180 components", "[adversarial][sm][epick]") { A::components<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epick: genus 6", "[adversarial][sm][epick]") { A::high_genus<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epick: already Delaunay, nothing changes", "[adversarial][sm][epick]") { A::already_delaunay<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epick: planar everywhere, flips only", "[adversarial][sm][epick]") { A::planar_everywhere<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epick: a zigzag double cone (120 sectors) finishes with the default rule", "[adversarial][termination][sm][epick]") { A::cascade_finishes<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epick: the zigzag double cone of 1200 sectors finishes with the default rule", "[adversarial][termination][sm][epick]") { A::cascade_1200_finishes<Mesh>(TAG); }
TEST_CASE("adversarial SM/Epick: the split cap stops the paper's rule on a cascade, input restored", "[adversarial][split-limit][sm][epick]") { A::split_cap_on_an_exploding_mesh<Mesh>(TAG); }
