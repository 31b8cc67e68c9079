#pragma once
#include "binning/layers.hpp"  // a format including the physics: must be refused
