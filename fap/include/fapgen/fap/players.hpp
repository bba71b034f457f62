// The FAP players whose readers fapgen knows, as one table that drives `--target`, help text
// and the player names in warnings.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace fapgen::fap {

enum class Player : std::uint8_t { xface, greta, greta_java, vreng, visage };

struct PlayerInfo {
    Player player;
    std::string_view key;     // as given to --target
    std::string_view display; // as named in messages
};

std::span<const PlayerInfo> player_table();
const PlayerInfo& player_info(Player player);
std::optional<Player> find_player(std::string_view key);

// The players a deviation would trip up.
class PlayerSet {
public:
    constexpr PlayerSet() = default;
    constexpr PlayerSet(std::initializer_list<Player> players) {
        for (Player p : players)
            bits_ |= bit(p);
    }
    static constexpr PlayerSet all() {
        return {Player::xface, Player::greta, Player::greta_java, Player::vreng, Player::visage};
    }

    constexpr bool contains(Player p) const { return (bits_ & bit(p)) != 0; }
    constexpr bool empty() const { return bits_ == 0; }
    constexpr bool intersects(PlayerSet other) const { return (bits_ & other.bits_) != 0; }
    constexpr void insert(Player p) { bits_ |= bit(p); }
    constexpr bool operator==(const PlayerSet&) const = default;

    // "Xface and visage", "Greta, VREng and visage"; empty set gives "".
    std::string names() const;
    // "xface,visage" for machine-readable reports.
    std::string keys() const;

private:
    static constexpr std::uint8_t bit(Player p) {
        return static_cast<std::uint8_t>(1u << static_cast<unsigned>(p));
    }
    std::uint8_t bits_ = 0;
};

} // namespace fapgen::fap
