// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The Catch2 main, compiled once into a static library shared by every test executable.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
