// p3p/p3p.hpp — umbrella header of the header-only p3p core (C++17, no dependencies).
#pragma once

#include "p3p/batch.hpp"
#include "p3p/camera.hpp"
#include "p3p/certify.hpp"
#include "p3p/input.hpp"
#include "p3p/invariant.hpp"
#include "p3p/params.hpp"
#include "p3p/pose.hpp"
#include "p3p/roots.hpp"
#include "p3p/solve.hpp"
#include "p3p/solve_certified.hpp"
