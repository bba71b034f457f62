#include "fapgen/fap/stream.hpp"

namespace fapgen::fap {

std::size_t value_token_count(const Mask& mask, bool one_token_per_fap) {
    std::size_t count = mask.count();
    if (!one_token_per_fap) {
        if (mask.test(kVisemeFap)) count += kVisemeFieldCount - 1;
        if (mask.test(kExpressionFap)) count += kExpressionFieldCount - 1;
    }
    return count;
}

} // namespace fapgen::fap
