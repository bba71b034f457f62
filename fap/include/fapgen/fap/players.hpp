// The FAP players whose readers fapgen knows, as one table that drives `--target`, help text
// and the player names in warnings.
#pragma once

#include <cstddef>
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

// What the players' readers hold (docs/fap-format.md, "Player limits").
//
// VREng reads the header line into 80 bytes, its newline and the end of the string included:
// the line may carry 78 bytes before its newline.
inline constexpr std::size_t kVrengHeaderBuffer = 80;
inline constexpr std::size_t kMaxHeaderLength = kVrengHeaderBuffer - 2;
// Xface reads the stream name into 255 bytes, the end of the string included.
inline constexpr std::size_t kXfaceNameBuffer = 255;
inline constexpr std::size_t kMaxNameLength = kXfaceNameBuffer - 1;
// Greta holds FAP 1 and FAP 2 in fixed arrays of 8000 frames: it crashes on frame 8001's.
inline constexpr std::int64_t kGretaHighLevelFrames = 8000;
// VREng stores the frame count in 16 bits: a larger count wraps modulo 65536.
inline constexpr std::int64_t kVrengMaxFrameCount = 65535;
// VREng divides every value of a version 2.0 file by 20; the other players show them as written.
inline constexpr double kVrengVersion20Divisor = 20.0;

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
