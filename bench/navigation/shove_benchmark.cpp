#include "shove_benchmark.hpp"

#include "fixed_text.hpp"
#include "warehouse_round.hpp"

#include <iostream>

namespace diddy::navigation {
namespace {

using bench::fixed;

constexpr double kFoundM = 0.02;  // an estimate within this of the truth again: found

std::string outcome(const TrialResult& result) {
    return fixed(result.max_error_after_shove_m, 3) + " m, " + (result.finished ? "arrived" : "did not arrive") +
           (result.contacts > 0 ? ", " + std::to_string(result.contacts) + " contacts" : "");
}

}  // namespace

int run_shove_benchmark(const ShoveBenchmarkOptions& options) {
    struct Where {
        double at_s;
        const char* name;
    };
    const Where places[] = {{40.0, "the road, east"}, {150.0, "aisle 8, north"}, {300.0, "the cross aisle, west"},
                            {450.0, "the road again, east"}};
    int found[2] = {0, 0}, shoves = 0;
    std::cout << "The warehouse round, seed " << options.seed
              << "; the estimate's worst error from 10 s after the shove (found: under " << fixed(kFoundM, 2)
              << " m):\n\n| at | shove | relocalise | never (relocalise_after_refusals = 0) |\n|---|---|---|---|\n";
    for (const Where& where : places) {
        for (const double d : {0.13, 0.2, 0.3}) {
            for (const bool north : {false, true}) {
                Shove shove;
                shove.at_s = where.at_s;
                (north ? shove.dy_m : shove.dx_m) = d;
                TrialResult results[2];
                for (int never = 0; never < 2; ++never) {
                    TrialSettings trial = warehouse_round(options.maps_dir, options.seed, true,
                                                          never ? "relocalise_after_refusals = 0\n" : "");
                    trial.shove = shove;
                    results[never] = run_trial(trial);
                    if (results[never].max_error_after_shove_m < kFoundM) ++found[never];
                }
                ++shoves;
                std::cout << "| " << fixed(where.at_s, 0) << " s, " << where.name << " | " << fixed(d, 2) << " m "
                          << (north ? "north" : "east") << " | " << outcome(results[0]) << " | " << outcome(results[1])
                          << " |\n";
                std::cerr << "shoves: " << shoves << " of 24\n";
            }
        }
    }
    std::cout << "\nFound again: " << found[0] << " of " << shoves << " with relocalise, " << found[1] << " of " << shoves
              << " without.\n";
    return 0;
}

}  // namespace diddy::navigation
