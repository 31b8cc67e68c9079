#pragma once
#include "io/schema.hpp"
