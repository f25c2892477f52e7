#include "precomp.hpp"
