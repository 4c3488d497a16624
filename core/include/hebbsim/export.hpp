// What libhebbsim exports. It is built with hidden visibility: only declarations marked
// HEBBSIM_API are part of the SDK a plugin may link against.
#pragma once

#define HEBBSIM_API __attribute__((visibility("default")))
