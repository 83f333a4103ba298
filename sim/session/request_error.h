#pragma once
// A request whose options cannot go together or name something that cannot be ("--model names the
// network: --gamma is the family's"): the caller's mistake, which a command line reports as a usage error.
#include <stdexcept>

namespace gap8::session {

class RequestError : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

} // namespace gap8::session
