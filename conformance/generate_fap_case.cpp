// Writes a conformance case too long to keep in the repository (thousands of frames) from its
// recipe, a NAME.gen file of four kinds of lines ('#' lines are comments):
//   header 2.1 NAME 25 8001   the header line, as written
//   frames 8001               how many frames follow, numbered from 0
//   mask 1 48                 the FAPs every frame masks on (none: an empty mask)
//   values 4 10 63 0 -500     the tokens of every data line after its frame number
// Usage: generate_fap_case RECIPE OUT
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: generate_fap_case RECIPE OUT\n";
        return 2;
    }
    std::ifstream recipe(argv[1]);
    if (!recipe) {
        std::cerr << argv[1] << ": cannot open the recipe\n";
        return 2;
    }
    std::string header, values, line;
    long long frames = -1;
    std::vector<char> mask(68, '0');
    for (int number = 1; std::getline(recipe, line); ++number) {
        std::istringstream words(line);
        std::string kind;
        if (!(words >> kind) || kind.front() == '#') continue;
        std::string rest;
        std::getline(words >> std::ws, rest);
        if (kind == "header") {
            header = rest;
        } else if (kind == "frames") {
            frames = std::atoll(rest.c_str());
        } else if (kind == "values") {
            values = rest;
        } else if (kind == "mask") {
            std::istringstream faps(rest);
            for (int fap = 0; faps >> fap;) {
                if (fap < 1 || fap > 68) {
                    std::cerr << argv[1] << ":" << number << ": FAP " << fap << " outside 1-68\n";
                    return 2;
                }
                mask[static_cast<std::size_t>(fap - 1)] = '1';
            }
        } else {
            std::cerr << argv[1] << ":" << number << ": unknown line '" << kind << "'\n";
            return 2;
        }
    }
    if (header.empty() || frames < 0) {
        std::cerr << argv[1] << ": expected a header line and a frames line\n";
        return 2;
    }
    std::string mask_line;
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (i > 0) mask_line += ' ';
        mask_line += mask[i];
    }
    std::ofstream out(argv[2], std::ios::binary | std::ios::trunc);
    out << header << '\n';
    for (long long i = 0; i < frames; ++i)
        out << mask_line << '\n' << i << (values.empty() ? "" : " ") << values << '\n';
    out.close();
    if (!out) {
        std::cerr << argv[2] << ": cannot write the case\n";
        return 2;
    }
    return 0;
}
