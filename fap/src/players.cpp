#include "fapgen/fap/players.hpp"

#include <array>
#include <vector>

namespace fapgen::fap {
namespace {

constexpr std::array<PlayerInfo, 5> kPlayers{{
    {Player::xface, "xface", "Xface"},
    {Player::greta, "greta", "Greta"},
    {Player::greta_java, "greta-java", "Greta Java"},
    {Player::vreng, "vreng", "VREng"},
    {Player::visage, "visage", "visage"},
}};

} // namespace

std::span<const PlayerInfo> player_table() {
    return kPlayers;
}

const PlayerInfo& player_info(Player player) {
    return kPlayers[static_cast<std::size_t>(player)];
}

std::optional<Player> find_player(std::string_view key) {
    for (const PlayerInfo& info : kPlayers)
        if (info.key == key) return info.player;
    return std::nullopt;
}

std::string PlayerSet::names() const {
    std::vector<std::string_view> names;
    for (const PlayerInfo& info : kPlayers)
        if (contains(info.player)) names.push_back(info.display);
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i > 0) out += i + 1 == names.size() ? " and " : ", ";
        out += names[i];
    }
    return out;
}

std::string PlayerSet::keys() const {
    std::string out;
    for (const PlayerInfo& info : kPlayers) {
        if (!contains(info.player)) continue;
        if (!out.empty()) out += ',';
        out += info.key;
    }
    return out;
}

} // namespace fapgen::fap
