// The DORY blob loader's errors on blobs written by the test (no ../shared data needed): a missing blob, a
// directory, a truncated or oversized one, a pipe; each names the file, the layer and both sizes.
#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include <sys/stat.h>

#include "kernels/net/family.h"
#include "kernels/weights/dory_blob.h"

using namespace gap8;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;

namespace {

/// A folder with a zero blob of the right size for every layer of PULP-Dronet v3 that has one.
std::filesystem::path blob_dir(const net::Network& n) {
    const auto dir = std::filesystem::temp_directory_path() / "gap8sim_test_blob_errors";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    for (const net::Layer& l : n.layers)
        if (weights::dory_blob_bytes(l) > 0)
            std::ofstream(dir / (l.dory_name + "_weights.hex"), std::ios::binary)
                << std::string(size_t(weights::dory_blob_bytes(l)), '\0');
    return dir;
}

} // namespace

TEST_CASE("DORY blob errors name the file, the layer, the expected and the actual size", "[ref][dory]") {
    const net::Network n = net::build_network({net::Block::ResBlock, 1.0, true});
    const auto dir = blob_dir(n);
    REQUIRE(weights::load_dory_params(n, dir.string()).layers.size() == 15);
    const std::string blob = (dir / "ConvBNRelu7_weights.hex").string();

    std::filesystem::resize_file(blob, 1000);
    CHECK_THROWS_WITH(weights::load_dory_params(n, dir.string()),
                      Equals(blob + ": 1000 bytes, but layer B2.conv2 (ConvBNRelu7) needs 37888 (36864 int8 "
                                    "weights + 1024 bytes of int64 k and lambda)"));
    std::filesystem::resize_file(blob, 37889);
    CHECK_THROWS_WITH(weights::load_dory_params(n, dir.string()),
                      Contains(blob + ": 37889 bytes, but layer B2.conv2 (ConvBNRelu7) needs 37888"));

    std::filesystem::remove(blob);
    CHECK_THROWS_WITH(weights::load_dory_params(n, dir.string()),
                      Equals(blob + ": cannot open: No such file or directory (the blob of layer B2.conv2 "
                                    "(ConvBNRelu7), 37888 bytes)"));

    std::filesystem::create_directory(blob);
    CHECK_THROWS_WITH(weights::load_dory_params(n, dir.string()),
                      Equals(blob + ": is a directory, not a DORY weight blob (the blob of layer B2.conv2 "
                                    "(ConvBNRelu7), 37888 bytes)"));
    std::filesystem::remove(blob);

    // A pipe has no size: it is read up to one byte more than the blob, so an endless one is an error too.
    REQUIRE(mkfifo(blob.c_str(), 0600) == 0);
    const auto old_sigpipe = std::signal(SIGPIPE, SIG_IGN); // the reader stops before the writer does
    std::thread writer([&] { std::ofstream(blob, std::ios::binary) << std::string(40000, '\1'); });
    CHECK_THROWS_WITH(weights::load_dory_params(n, dir.string()),
                      Contains(blob + ": more than 37888 bytes, but layer B2.conv2"));
    writer.join();
    std::signal(SIGPIPE, old_sigpipe);
    std::filesystem::remove_all(dir);
}
