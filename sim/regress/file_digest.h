#pragma once
// The SHA-256 of a file's content (OpenSSL's libcrypto), as `sha256sum` prints it: what a baseline keeps of
// its run files so that a check refuses one that changed since.
#include <string>

namespace gap8::regress {

/// 64 lowercase hex digits; a file that cannot be read throws std::runtime_error naming it.
std::string file_sha256(const std::string& path);

} // namespace gap8::regress
