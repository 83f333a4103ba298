// Writes the fuzz seed corpus: small synthetic .rld files (versions 3 and 4, several channel sets)
// into the directory given as the only argument.
#include <iostream>

#include "sim/trace/rld_writer.h"
#include "sim/trace/synthetic_trace.h"

int main(int argc, char** argv) {
    using namespace gap8::trace;
    if (argc != 2) {
        std::cerr << "usage: write_seeds DIR\n";
        return 2;
    }
    std::string dir = argv[1];
    auto write = [&](const Trace& t, const std::string& name) {
        RldWriter w(dir + "/" + name, t.info);
        for (size_t r = 0; r < t.rows(); ++r)
            w.add_row(t.row(r));
        w.finish();
    };
    for (uint16_t version : {3, 4}) {
        SyntheticSpec spec;
        spec.file_version = version;
        spec.block_size = 8;
        spec.samples = 40;
        write(synthetic_trace(spec), "synthetic_v" + std::to_string(version) + ".rld");
    }
    Trace analog;
    analog.info.block_size = 2;
    analog.info.channels = {{"V1", Unit::Volt, -8}, {"DT", Unit::Second, -9}};
    analog.values = {1, -2, 3, -4, 5, -6, 7, -8};
    write(analog, "analog_only_v4.rld");
    std::cout << "wrote the seeds into " << dir << "\n";
    return 0;
}
