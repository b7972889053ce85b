// Writes the seed corpus: for every type, its samples with 0, 1 and 2 elements per array
// (tests/support/wire_samples.hpp), each behind the byte that selects the type, into
// DIR/<type>/<type>-<elements>. Usage: write_seeds DIR
#include "fuzzed_types.hpp"
#include "wire_samples.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

struct SeedWriter {
    std::filesystem::path directory;
    std::uint8_t selector;

    template <class T>
    void operator()() const {
        const std::filesystem::path folder = directory / T::getTypeName();
        std::filesystem::create_directories(folder);
        for (int elements = 0; elements <= 2; ++elements) {
            const test::wire::Bytes bytes = test::wire::sample<T>(elements).bytes;
            std::ofstream file(folder / (std::string(T::getTypeName()) + "-" + std::to_string(elements)), std::ios::binary);
            file.put(static_cast<char>(selector));
            file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        }
        std::printf("%s\n", T::getTypeName());
    }
};

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
        return 2;
    }
    for (std::size_t selector = 0; selector < fuzz::type_count; ++selector) {
        fuzz::with_type(static_cast<std::uint8_t>(selector), SeedWriter{argv[1], static_cast<std::uint8_t>(selector)});
    }
    return 0;
}
