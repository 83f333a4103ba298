// Inputs of the reference: the PGM reader, the deployed app's crop and the synthetic image.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "kernels/ref/image.h"

using namespace gap8::ref;
using Catch::Matchers::Contains;

namespace {

std::string temp_file(const std::string& name, const std::string& bytes) {
    const std::string path = (std::filesystem::temp_directory_path() / ("gap8sim_test_" + name)).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

/// A P5 image whose pixel (y, x) is (y * 7 + x) & 255, with a comment in the header.
std::string pgm(int w, int h, const std::string& maxval = "255") {
    std::string s =
        "P5\n# written by a test\n" + std::to_string(w) + " " + std::to_string(h) + "\n" + maxval + "\n";
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            s += char((y * 7 + x) & 255);
    return s;
}

} // namespace

TEST_CASE("read_pgm: 200x200 P5 is used as is", "[ref]") {
    Tensor t = load_input_image(temp_file("ok.pgm", pgm(200, 200)), false);
    REQUIRE(t.shape == gap8::net::Shape{200, 200, 1});
    CHECK(t.at(0, 0, 0) == 0);
    CHECK(t.at(3, 5, 0) == 26);
    CHECK(t.at(199, 199, 0) == ((199 * 7 + 199) & 255));
}

TEST_CASE("read_pgm errors name the file and the problem", "[ref]") {
    CHECK_THROWS_WITH(read_pgm("/nonexistent/x.pgm"), Contains("/nonexistent/x.pgm: cannot open"));
    CHECK_THROWS_WITH(read_pgm(temp_file("p2.pgm", "P2\n2 2\n255\n0 0 0 0\n")), Contains("not a binary PGM"));
    CHECK_THROWS_WITH(read_pgm(temp_file("16.pgm", pgm(2, 2, "65535"))), Contains("only 8-bit"));
    std::string cut = pgm(200, 200);
    cut.resize(cut.size() - 10);
    CHECK_THROWS_WITH(read_pgm(temp_file("cut.pgm", cut)), Contains("truncated"));
    CHECK_THROWS_WITH(read_pgm(temp_file("bad.pgm", "P5\n20x 2\n255\n")), Contains("bad width"));
}

TEST_CASE("other sizes need the crop; the crop is the app's bottom-centre window", "[ref]") {
    const std::string qvga = temp_file("qvga.pgm", pgm(324, 244));
    CHECK_THROWS_WITH(load_input_image(qvga, false), Contains("324x244") && Contains("--crop"));
    Tensor t = load_input_image(qvga, true);
    REQUIRE(t.shape == gap8::net::Shape{200, 200, 1});
    // rows 44-243, columns 62-261 of the frame (workload.md section 0)
    CHECK(t.at(0, 0, 0) == ((44 * 7 + 62) & 255));
    CHECK(t.at(199, 199, 0) == ((243 * 7 + 261) & 255));
    CHECK_THROWS_WITH(load_input_image(temp_file("small.pgm", pgm(100, 300)), true), Contains("smaller"));
}

TEST_CASE("the synthetic image is deterministic and not flat", "[ref]") {
    Tensor a = synthetic_image(), b = synthetic_image();
    REQUIRE(a.shape == gap8::net::Shape{200, 200, 1});
    CHECK(a.data == b.data);
    auto [lo, hi] = std::minmax_element(a.data.begin(), a.data.end());
    CHECK(int(*hi) - int(*lo) > 100);
}
