// Mutations of valid inputs for the property tests: byte and line edits, extreme numbers,
// encodings, each reproducible from a seeded generator.
#pragma once

#include <cstddef>
#include <random>
#include <string>
#include <vector>

namespace fapgen::test {

// Uniform index below n (0 when n is 0).
std::size_t pick(std::mt19937_64& rng, std::size_t n);

// Lines with their line endings; join() puts them back together.
std::vector<std::string> split_lines(const std::string& s);
std::string join(const std::vector<std::string>& lines);

struct MutationTokens {
    std::vector<std::string> interesting; // inserted anywhere: what matters to the grammar
    std::vector<std::string> extremes;    // put in place of a number
};

// Replaces a run of digits (a number as most formats write it) with one of `extremes`.
void replace_number(std::string& s, std::mt19937_64& rng, const std::vector<std::string>& extremes);

// One to four edits of `s`.
std::string mutate(std::string s, std::mt19937_64& rng, const MutationTokens& tokens);

} // namespace fapgen::test
