// Symbol visibility. The core and every plugin are compiled with
// -fvisibility=hidden, so the core's public API is marked explicitly and a
// plugin's internals never interpose on another library's.
#pragma once

#define LADDERFLOW_API __attribute__((visibility("default")))
#define LADDERFLOW_LOCAL __attribute__((visibility("hidden")))
