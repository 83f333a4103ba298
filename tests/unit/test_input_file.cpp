// ref::InputFile on FIFOs: opened without blocking, a writer that opens late is waited for (within
// kFifoWriterWaitMs), a FIFO that no one writes reads as empty instead of waiting forever.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <sys/stat.h>

#include "kernels/ref/input_file.h"

using namespace gap8;
namespace fs = std::filesystem;

namespace {

std::string fifo(const char* name) {
    const fs::path dir = fs::path(GAP8SIM_BINARY_DIR) / "tests" / "input_file";
    fs::create_directories(dir);
    const std::string path = (dir / name).string();
    fs::remove(path);
    REQUIRE(mkfifo(path.c_str(), 0600) == 0);
    return path;
}

} // namespace

TEST_CASE("InputFile reads a FIFO whose writer opens after the reader", "[input_file]") {
    const std::string path = fifo("late_writer");
    std::thread writer([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        std::ofstream(path, std::ios::binary) << std::string(100000, 'x');
    });
    ref::InputFile f(path, "a test file");
    std::string bytes;
    CHECK(f.read_into(bytes, 200000) == 100000);
    writer.join();
    CHECK(bytes == std::string(100000, 'x'));
}

TEST_CASE("InputFile reads a FIFO that no one writes as empty, without waiting for a writer",
          "[input_file]") {
    const std::string path = fifo("no_writer");
    const auto start = std::chrono::steady_clock::now();
    ref::InputFile f(path, "a test file");
    std::string bytes;
    CHECK(f.read_into(bytes, 100) == 0);
    const auto waited = std::chrono::steady_clock::now() - start;
    CHECK(waited >= std::chrono::milliseconds(ref::kFifoWriterWaitMs));
    CHECK(waited < std::chrono::milliseconds(ref::kFifoWriterWaitMs + 5000));
}
