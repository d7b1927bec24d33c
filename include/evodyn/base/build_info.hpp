#pragma once
// Which evodyn this is: results are bit-identical only within one build, so `evodyn --version`
// and every result.json name it.
namespace evodyn {

const char* evodyn_version();  // the CMake project version, e.g. "0.1.0"
const char* evodyn_commit();   // `git describe --always --dirty` when the build was configured, or "unknown"

}  // namespace evodyn
