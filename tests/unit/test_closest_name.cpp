// The did-you-mean of an unknown option or key (sim/config/closest_name.h): the distance and the choice.
#include <catch2/catch.hpp>

#include "sim/config/closest_name.h"

using namespace gap8::config;

TEST_CASE("closest option: the edit distance counts insertions, deletions and substitutions",
          "[did_you_mean]") {
    CHECK(edit_distance("", "") == 0);
    CHECK(edit_distance("network", "network") == 0);
    CHECK(edit_distance("netwrk", "network") == 1);   // one deletion
    CHECK(edit_distance("netwoork", "network") == 1); // one insertion
    CHECK(edit_distance("netwark", "network") == 1);  // one substitution
    CHECK(edit_distance("kitten", "sitting") == 3);
    CHECK(edit_distance("", "abc") == 3);
    CHECK(edit_distance("abc", "") == 3);
    CHECK(edit_distance("gamma", "gmaam") == edit_distance("gmaam", "gamma"));
}

TEST_CASE("closest option: a prefix names its shortest completion, a typo its nearest name",
          "[did_you_mean]") {
    const std::vector<std::string> names = {"network",    "gamma", "trace-dir", "trace-dir-extra",
                                            "max-cycles", "cores", "crop",      "config"};
    CHECK(closest_name("trace", names) == "trace-dir"); // a prefix: the shortest completion
    CHECK(closest_name("netwrk", names) == "network");
    CHECK(closest_name("gama", names) == "gamma");
    CHECK(closest_name("max-cycle", names) == "max-cycles");
    CHECK(closest_name("cores", names) == "cores"); // itself (the parser knows it: never asked)
    CHECK(closest_name("xyzzy", names).empty());    // nothing near
    CHECK(closest_name("", names).empty());
    // Within max(2, length / 4): two edits of a short name are near, three are not.
    CHECK(closest_name("crpx", names) == "crop");
    CHECK(closest_name("qqqp", names).empty());
    // A tie goes to the first in the list.
    CHECK(closest_name("corp", names) == "cores"); // cores: 2 edits, crop: 2 edits, cores first
}
