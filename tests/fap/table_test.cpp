// The FAP table against the MPEG-4 facial animation parameter list.
#include "fapgen/fap/players.hpp"
#include "fapgen/fap/table.hpp"

#include <gtest/gtest.h>
#include <set>
#include <string>

namespace fapgen::fap {
namespace {

// The group of each FAP, by range.
int spec_group(int fap) {
    if (fap <= 2) return 1;
    if (fap <= 18) return 2;
    if (fap <= 30) return 3;
    if (fap <= 38) return 4;
    if (fap <= 42) return 5;
    if (fap <= 47) return 6;
    if (fap <= 50) return 7;
    if (fap <= 60) return 8;
    if (fap <= 64) return 9;
    return 10;
}

// Quantiser steps: "1 for FAPs 1-2; 4 for 3; 2 for 4-13, 31-36, 39-42, 51-60; 128 for 23-26;
// 512 for 47; 170 for 48-50; 1 elsewhere."
int spec_step(int fap) {
    auto in = [fap](int a, int b) { return fap >= a && fap <= b; };
    if (fap == 3) return 4;
    if (in(4, 13) || in(31, 36) || in(39, 42) || in(51, 60)) return 2;
    if (in(23, 26)) return 128;
    if (fap == 47) return 512;
    if (in(48, 50)) return 170;
    return 1;
}

// The unit of each FAP (51-60 "as 4-13").
Unit spec_unit(int fap) {
    using enum Unit;
    if (fap >= 51 && fap <= 60) return spec_unit(fap - 47);
    switch (fap) {
    case 1:
    case 2:
        return none;
    case 6:
    case 7:
    case 15:
    case 43:
    case 45:
        return MW;
    case 19:
    case 20:
    case 21:
    case 22:
    case 29:
    case 30:
        return IRISD;
    case 23:
    case 24:
    case 25:
    case 26:
    case 47:
    case 48:
    case 49:
    case 50:
        return AU;
    case 27:
    case 28:
    case 37:
    case 38:
    case 39:
    case 40:
        return ES;
    default:
        break;
    }
    if ((fap >= 31 && fap <= 36) || fap == 41 || fap == 42 || fap >= 61) return ENS;
    return MNS; // 3-5, 8-14, 16-18, 44, 46
}

TEST(FapTable, Has68RowsNumberedInOrder) {
    ASSERT_EQ(fap_table().size(), 68u);
    for (int i = 0; i < 68; ++i)
        EXPECT_EQ(fap_table()[static_cast<std::size_t>(i)].number, i + 1);
    EXPECT_EQ(&fap_info(1), &fap_table()[0]);
    EXPECT_EQ(&fap_info(68), &fap_table()[67]);
}

TEST(FapTable, NamesAreUniqueIdentifiers) {
    std::set<std::string_view> names;
    for (const FapInfo& fap : fap_table()) {
        EXPECT_FALSE(fap.name.empty());
        EXPECT_EQ(fap.name.find(' '), std::string_view::npos) << fap.name;
        EXPECT_TRUE(names.insert(fap.name).second) << "duplicate " << fap.name;
    }
}

TEST(FapTable, GroupsStepsAndUnitsFollowTheSpec) {
    for (const FapInfo& fap : fap_table()) {
        EXPECT_EQ(fap.group, spec_group(fap.number)) << "FAP " << fap.number;
        EXPECT_EQ(fap.quantiser_step, spec_step(fap.number)) << "FAP " << fap.number;
        EXPECT_EQ(fap.unit, spec_unit(fap.number)) << "FAP " << fap.number;
    }
}

TEST(FapTable, OneDirectionalFapsAreThoseTheSpecMarksU) {
    const std::set<int> unidirectional{3, 14, 41, 42, 47};
    for (const FapInfo& fap : fap_table()) {
        if (fap.number <= 2) {
            EXPECT_FALSE(fap.bidirectional);
            EXPECT_TRUE(fap.positive.empty());
            continue;
        }
        EXPECT_EQ(fap.bidirectional, !unidirectional.contains(fap.number)) << fap.number;
        EXPECT_FALSE(fap.positive.empty()) << fap.number;
    }
}

TEST(FapTable, SpotChecks) {
    const FapInfo& viseme = fap_info(1);
    EXPECT_EQ(viseme.name, "viseme");
    EXPECT_EQ(viseme.unit, Unit::none);
    EXPECT_EQ(fap_info(2).name, "expression");

    const FapInfo& jaw = fap_info(3);
    EXPECT_EQ(jaw.name, "open_jaw");
    EXPECT_EQ(jaw.unit, Unit::MNS);
    EXPECT_FALSE(jaw.bidirectional);
    EXPECT_EQ(jaw.positive, "down");
    EXPECT_EQ(jaw.quantiser_step, 4);

    const FapInfo& pitch = fap_info(kHeadPitchFap);
    EXPECT_EQ(pitch.number, 48);
    EXPECT_EQ(pitch.name, "head_pitch");
    EXPECT_EQ(pitch.unit, Unit::AU);
    EXPECT_TRUE(pitch.bidirectional);
    EXPECT_EQ(pitch.positive, "down");
    EXPECT_EQ(pitch.group, 7);
    EXPECT_EQ(pitch.quantiser_step, 170);

    EXPECT_EQ(fap_info(49).name, "head_yaw");
    EXPECT_EQ(fap_info(49).positive, "left");
    EXPECT_EQ(fap_info(50).name, "head_roll");
    EXPECT_EQ(fap_info(50).positive, "right");

    EXPECT_EQ(fap_info(47).name, "tongue_roll");
    EXPECT_EQ(fap_info(47).positive, "concave upward");
    EXPECT_EQ(fap_info(19).name, "close_t_l_eyelid");
    EXPECT_EQ(fap_info(22).name, "close_b_r_eyelid");
    EXPECT_EQ(fap_info(22).positive, "up");
    EXPECT_EQ(fap_info(37).name, "squeeze_l_eyebrow");
    EXPECT_EQ(fap_info(37).positive, "right");
    EXPECT_EQ(fap_info(38).positive, "left");
    EXPECT_EQ(fap_info(39).name, "puff_l_cheek");
    EXPECT_EQ(fap_info(39).unit, Unit::ES);
    EXPECT_EQ(fap_info(64).name, "bend_nose");
    EXPECT_EQ(fap_info(68).name, "pull_r_ear");
    EXPECT_EQ(fap_info(68).positive, "right");
}

TEST(FapTable, OuterLipFapsMirrorTheInnerOnes) {
    for (int fap = 51; fap <= 60; ++fap) {
        const FapInfo& outer = fap_info(fap);
        const FapInfo& inner = fap_info(fap - 47);
        EXPECT_EQ(std::string(outer.name), std::string(inner.name) + "_o");
        EXPECT_EQ(outer.unit, inner.unit);
        EXPECT_EQ(outer.positive, inner.positive);
        EXPECT_EQ(outer.quantiser_step, inner.quantiser_step);
    }
}

TEST(FapTable, FindByNameAndNumber) {
    EXPECT_EQ(find_fap("head_pitch"), 48);
    EXPECT_EQ(find_fap("48"), 48);
    EXPECT_EQ(find_fap("viseme"), 1);
    EXPECT_EQ(find_fap("1"), 1);
    EXPECT_EQ(find_fap("68"), 68);
    EXPECT_EQ(find_fap("pull_r_ear"), 68);
    for (const FapInfo& fap : fap_table()) {
        EXPECT_EQ(find_fap(fap.name), fap.number);
        EXPECT_EQ(find_fap(std::to_string(fap.number)), fap.number);
    }
    EXPECT_EQ(find_fap("0"), std::nullopt);
    EXPECT_EQ(find_fap("69"), std::nullopt);
    EXPECT_EQ(find_fap("-1"), std::nullopt);
    EXPECT_EQ(find_fap(""), std::nullopt);
    EXPECT_EQ(find_fap("48x"), std::nullopt);
    EXPECT_EQ(find_fap("head pitch"), std::nullopt);
    EXPECT_EQ(find_fap("nod"), std::nullopt);
}

TEST(FapUnits, TableAndDegrees) {
    EXPECT_EQ(unit_info(Unit::AU).key, "AU");
    EXPECT_EQ(unit_info(Unit::MNS).key, "MNS");
    EXPECT_EQ(unit_info(Unit::IRISD).key, "IRISD");
    for (const UnitInfo& u : unit_table())
        EXPECT_EQ(&unit_info(u.unit), &u);
    // 1e-5 rad per AU: one degree (pi/180 rad) is 1745.33 AU.
    EXPECT_NEAR(au_to_degrees(1745.3292519943295), 1.0, 1e-12);
    EXPECT_NEAR(au_to_degrees(-5200), -2.97938, 1e-4);
    EXPECT_DOUBLE_EQ(au_to_degrees(0), 0.0);
}

TEST(Players, TableNamesAndSets) {
    EXPECT_EQ(player_table().size(), 5u);
    EXPECT_EQ(find_player("xface"), Player::xface);
    EXPECT_EQ(find_player("greta-java"), Player::greta_java);
    EXPECT_EQ(find_player("Greta"), std::nullopt);
    EXPECT_EQ(player_info(Player::vreng).display, "VREng");
    EXPECT_EQ((PlayerSet{Player::xface, Player::visage}).names(), "Xface and visage");
    EXPECT_EQ((PlayerSet{Player::greta, Player::vreng, Player::visage}).names(),
              "Greta, VREng and visage");
    EXPECT_EQ((PlayerSet{Player::xface, Player::visage}).keys(), "xface,visage");
    EXPECT_EQ(PlayerSet{}.names(), "");
    EXPECT_TRUE(PlayerSet{}.empty());
    EXPECT_EQ(PlayerSet::all().keys(), "xface,greta,greta-java,vreng,visage");
}

} // namespace
} // namespace fapgen::fap
