// The phone sets' viseme tables, the choice of set, mouth shapes and the split of syllables.
// The inventories below are written from the notations' own lists (LSHK Jyutping initials and
// finals, the Pinyin syllable table, the phoneme events espeak-ng emits, ARPAbet's 39, Polly's
// viseme codes, Azure's IDs, X-SAMPA symbols), not taken from the tables under test.
#include "fapgen/synth/lips/phone_sets.hpp"
#include "fapgen/synth/timing.hpp"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

namespace fapgen::synth::lips {
namespace {

std::vector<std::string> words(std::string_view text) {
    std::vector<std::string> out;
    std::istringstream in{std::string(text)};
    for (std::string w; in >> w;)
        out.push_back(w);
    return out;
}

constexpr std::string_view kJyutpingInitials = "b p m f d t n l g k ng h gw kw w z c s j";
constexpr std::string_view kJyutpingFinals =
    "aa aai aau aam aan aang aap aat aak a ai au am an ang ap at ak e ei eu em eng ep ek i iu im "
    "in ing ip it ik o oi ou on ong ot ok u ui un ung ut uk oe oeng oet oek eoi eon eot yu yun "
    "yut";

constexpr std::string_view kPinyinSyllables =
    "a o e ai ei ao ou an en ang eng er yi ya ye yao you yan yin yang ying yong wu wa wo wai wei "
    "wan wen wang weng yu yue yuan yun "
    "ba bo bai bei bao ban ben bang beng bi bie biao bian bin bing bu "
    "pa po pai pei pao pou pan pen pang peng pi pie piao pian pin ping pu "
    "ma mo me mai mei mao mou man men mang meng mi mie miao miu mian min ming mu "
    "fa fo fei fou fan fen fang feng fu "
    "da de dai dei dao dou dan den dang deng dong di die diao diu dian ding du duo dui duan dun "
    "ta te tai tao tou tan tang teng tong ti tie tiao tian ting tu tuo tui tuan tun "
    "na ne nai nei nao nou nan nen nang neng nong ni nie niao niu nian nin niang ning nu nuo "
    "nuan nv nüe "
    "la le lai lei lao lou lan lang leng long li lia lie liao liu lian lin liang ling lu luo "
    "luan lun lü lüe "
    "ga ge gai gei gao gou gan gen gang geng gong gu gua guo guai gui guan gun guang "
    "ka ke kai kao kou kan ken kang keng kong ku kua kuo kuai kui kuan kun kuang "
    "ha he hai hei hao hou han hen hang heng hong hu hua huo huai hui huan hun huang "
    "ji jia jie jiao jiu jian jin jiang jing jiong ju jue juan jun "
    "qi qia qie qiao qiu qian qin qiang qing qiong qu que quan qun "
    "xi xia xie xiao xiu xian xin xiang xing xiong xu xue xuan xun "
    "zha zhe zhi zhai zhei zhao zhou zhan zhen zhang zheng zhong zhu zhua zhuo zhuai zhui zhuan "
    "zhun zhuang "
    "cha che chi chai chao chou chan chen chang cheng chong chu chua chuo chuai chui chuan chun "
    "chuang "
    "sha she shi shai shei shao shou shan shen shang sheng shu shua shuo shuai shui shuan shun "
    "shuang "
    "re ri rao rou ran ren rang reng rong ru rua ruo rui ruan run "
    "za ze zi zai zei zao zou zan zen zang zeng zong zu zuo zui zuan zun "
    "ca ce ci cai cao cou can cen cang ceng cong cu cuo cui cuan cun "
    "sa se si sai sao sou san sen sang seng song su suo sui suan sun";

// Phoneme events espeak-ng emits (its yue-Latn-jyutping and cmn-latn-pinyin voices).
constexpr std::string_view kEspeakYue =
    "b p m f d t n l g k N h w j z c s aa aai aau a ai au e ei eu i iu o oi ou u ui oe eo eoi yu "
    "ang aang ing ong ung oeng ng _ _: _|";
constexpr std::string_view kEspeakCmn =
    "p ph t th k kh ts tsh ts. ts.h tS; tS;h f s s. z. S; X m n N l j w ; A a @ @r E o o- i i. "
    "i[ u y ai ei Au ou ong iA iE io iou ua uai uei uo u@ y& y@ yE yi yu _ _: _|";
constexpr std::string_view kArpabet =
    "AA AE AH AO AW AY B CH D DH EH ER EY F G HH IH IY JH K L M N NG OW OY P R S SH T TH UH UW V "
    "W Y Z ZH";
constexpr std::string_view kPolly = "p t S T f k i r s u @ a e E o O sil J";
// X-SAMPA consonants and vowels, and labels as MBROLA voices and phone_grouping write them.
constexpr std::string_view kXsampa =
    "p b t d k g q ? m n N J f v T D s z S Z x X G h h\\ C j w H l L r r\\ 4 R ts dz tS dZ "
    "ts\\ tC ts` s` z` s\\ z\\ n` l` "
    "i y 1 } M u I Y U e 2 8 7 o E 9 3 @ V O { 6 a & A Q @` "
    "p_h t_h k_h ts_h tS_h ts`_h ts\\_h tC_h k_w kw k_w_h kw_h p_} t_} k_} m= z= r\\` i` i\\ "
    "a: i: u: y: O: 9: a:i aI eI aU AU oU @U OI Ei ou jE wO HE y{ ja jA jU wa _";

std::optional<PhoneMouth> mouth(PhoneSet set, std::string_view phone) {
    return phone_mouth(set, phone);
}

void expect_valid(const PhoneMouth& m, std::string_view what) {
    ASSERT_FALSE(m.steps.empty()) << what;
    double sum = 0;
    for (const VisemeStep& s : m.steps) {
        EXPECT_GT(s.share, 0) << what;
        EXPECT_GT(s.amplitude, 0) << what;
        EXPECT_LE(s.amplitude, 1) << what;
        sum += s.share;
    }
    EXPECT_NEAR(sum, 1.0, 1e-9) << what;
}

void expect_all_mapped(PhoneSet set, std::string_view inventory) {
    for (const std::string& p : words(inventory)) {
        std::optional<PhoneMouth> m = mouth(set, p);
        ASSERT_TRUE(m) << phone_set_info(set).key << " '" << p << "'";
        expect_valid(*m, p);
    }
}

// ---- every phone of every inventory maps ----------------------------------------------------

TEST(Inventory, EveryJyutpingSyllableSplitsAndEveryPartMaps) {
    const FrameClock clock{25};
    std::size_t syllables = 0;
    std::vector<std::string> initials = words(kJyutpingInitials);
    initials.push_back(""); // null initial
    for (const std::string& initial : initials)
        for (const std::string& final : words(kJyutpingFinals)) {
            std::string syllable = initial + final + "1";
            auto parts = split_syllable_phones(syllable, Language::yue,
                                               {0, 220 * kTicksPerMillisecond}, clock);
            // initial, then nucleus and any coda: at least as many parts as written pieces
            EXPECT_GE(parts.size(), initial.empty() ? 1u : 2u) << syllable;
            for (const auto& part : parts) {
                std::optional<PhoneMouth> m = mouth(PhoneSet::jyutping, part.value);
                ASSERT_TRUE(m) << syllable << " part '" << part.value << "'";
                expect_valid(*m, part.value);
            }
            // the syllable and its final as single labels (phone timing written in Jyutping)
            EXPECT_TRUE(mouth(PhoneSet::jyutping, syllable)) << syllable;
            EXPECT_TRUE(mouth(PhoneSet::jyutping, final)) << final;
            ++syllables;
        }
    EXPECT_EQ(syllables, 20u * 56u);
    for (std::string_view syllabic : {"m4", "ng5"}) {
        auto parts = split_syllable_phones(syllabic, Language::yue, {0, 2000000}, clock);
        ASSERT_EQ(parts.size(), 1u);
        EXPECT_TRUE(mouth(PhoneSet::jyutping, parts[0].value));
    }
    expect_all_mapped(PhoneSet::jyutping, kJyutpingInitials);
}

TEST(Inventory, EveryPinyinSyllableSplitsAndEveryPartMaps) {
    const FrameClock clock{25};
    std::vector<std::string> syllables = words(kPinyinSyllables);
    EXPECT_GT(syllables.size(), 390u);
    int tone = 0;
    for (const std::string& base : syllables) {
        std::string syllable = base + std::to_string(tone++ % 4 + 1);
        auto parts =
            split_syllable_phones(syllable, Language::cmn, {0, 220 * kTicksPerMillisecond}, clock);
        ASSERT_FALSE(parts.empty());
        EXPECT_NE(parts[0].value, syllable) << "not split: " << syllable;
        for (const auto& part : parts) {
            std::optional<PhoneMouth> m = mouth(PhoneSet::pinyin, part.value);
            ASSERT_TRUE(m) << syllable << " part '" << part.value << "'";
            expect_valid(*m, part.value);
        }
        EXPECT_TRUE(mouth(PhoneSet::pinyin, syllable)) << syllable;
    }
}

TEST(Inventory, EspeakNgPhonemeEventsMap) {
    expect_all_mapped(PhoneSet::espeak_yue, kEspeakYue);
    expect_all_mapped(PhoneSet::espeak_cmn, kEspeakCmn);
    // as `-x` writes them: stress marks and tone digits
    EXPECT_EQ(mouth(PhoneSet::espeak_yue, "'aa3"), mouth(PhoneSet::espeak_yue, "aa"));
    EXPECT_EQ(mouth(PhoneSet::espeak_yue, "aai3"), mouth(PhoneSet::espeak_yue, "aai"));
    EXPECT_EQ(mouth(PhoneSet::espeak_yue, ",i1"), mouth(PhoneSet::espeak_yue, "i"));
    EXPECT_EQ(mouth(PhoneSet::espeak_cmn, "'ai51"), mouth(PhoneSet::espeak_cmn, "ai"));
    EXPECT_EQ(mouth(PhoneSet::espeak_cmn, "u@35"), mouth(PhoneSet::espeak_cmn, "u@"));
}

TEST(Inventory, ArpabetsThirtyNineInAnyCaseWithStress) {
    std::vector<std::string> phones = words(kArpabet);
    ASSERT_EQ(phones.size(), 39u);
    expect_all_mapped(PhoneSet::arpabet, kArpabet);
    for (const std::string& p : phones) {
        std::string lower;
        for (char c : p)
            lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        EXPECT_EQ(mouth(PhoneSet::arpabet, lower), mouth(PhoneSet::arpabet, p)) << p;
        for (const char* stress : {"0", "1", "2"})
            EXPECT_EQ(mouth(PhoneSet::arpabet, p + stress), mouth(PhoneSet::arpabet, p)) << p;
    }
    EXPECT_FALSE(mouth(PhoneSet::arpabet, "AY3"));
}

TEST(Inventory, PollysEighteenVisemes) {
    ASSERT_EQ(words(kPolly).size(), 18u);
    expect_all_mapped(PhoneSet::polly, kPolly);
    EXPECT_EQ(mouth(PhoneSet::polly, "sil")->phone_class, PhoneClass::pause);
}

TEST(Inventory, AzureIdsZeroToTwentyOne) {
    for (int id = 0; id <= 21; ++id) {
        std::optional<PhoneMouth> m = mouth(PhoneSet::azure, std::to_string(id));
        ASSERT_TRUE(m) << id;
        expect_valid(*m, std::to_string(id));
    }
    EXPECT_EQ(mouth(PhoneSet::azure, "0")->phone_class, PhoneClass::pause);
    EXPECT_FALSE(mouth(PhoneSet::azure, "22"));
    // IDs of the Azure/SAPI table: 21 p b m, 18 f v, 7 w u, 12 h (transparent)
    EXPECT_EQ(mouth(PhoneSet::azure, "21")->steps[0].viseme, Viseme::pbm);
    EXPECT_EQ(mouth(PhoneSet::azure, "18")->steps[0].viseme, Viseme::fv);
    EXPECT_EQ(mouth(PhoneSet::azure, "7")->steps[0].viseme, Viseme::u);
    EXPECT_TRUE(mouth(PhoneSet::azure, "12")->transparent);
    ASSERT_EQ(mouth(PhoneSet::azure, "11")->steps.size(), 2u); // aɪ: a, then i
    EXPECT_EQ(mouth(PhoneSet::azure, "11")->steps[1].viseme, Viseme::i);
}

TEST(Inventory, XsampaSymbolsAndMbrolaLabels) {
    expect_all_mapped(PhoneSet::xsampa, kXsampa);
    EXPECT_EQ(mouth(PhoneSet::xsampa, "t_h"), mouth(PhoneSet::xsampa, "t"));
    EXPECT_TRUE(mouth(PhoneSet::xsampa, "p_}")->unreleased);
    auto kw = mouth(PhoneSet::xsampa, "k_w");
    ASSERT_EQ(kw->steps.size(), 2u);
    EXPECT_EQ(kw->steps[1].viseme, Viseme::u);
    EXPECT_FALSE(mouth(PhoneSet::xsampa, "t_h!"));
}

TEST(Inventory, ListsWhatItMaps) {
    for (const PhoneSetInfo& info : phone_set_table()) {
        std::vector<std::string> inventory = phone_inventory(info.set);
        EXPECT_FALSE(inventory.empty()) << info.key;
        for (const std::string& p : inventory)
            EXPECT_TRUE(mouth(info.set, p)) << info.key << " '" << p << "'";
        EXPECT_EQ(find_phone_set(info.key), info.set);
    }
    EXPECT_FALSE(find_phone_set("ipa"));
}

TEST(Inventory, SilencesArePauses) {
    for (const PhoneSetInfo& info : phone_set_table())
        for (std::string_view s : {"", "sil", "sp", "pau", "_", "_:", "_|"})
            if (info.set != PhoneSet::polly && info.set != PhoneSet::azure) {
                auto m = mouth(info.set, s);
                ASSERT_TRUE(m) << info.key << " '" << s << "'";
                EXPECT_EQ(m->phone_class, PhoneClass::pause) << info.key << " '" << s << "'";
                EXPECT_EQ(m->steps[0].viseme, Viseme::sil);
            }
}

// ---- docs/phone-sets.md lists what the tables do ---------------------------------------------

// Cells of a Markdown table row, "\|" unescaped.
std::vector<std::string> cells(const std::string& row) {
    std::vector<std::string> out;
    std::string cell;
    for (std::size_t i = 1; i < row.size(); ++i) {
        if (row[i] == '\\' && i + 1 < row.size() && row[i + 1] == '|') {
            cell += '|';
            ++i;
        } else if (row[i] == '|') {
            out.push_back(cell.substr(cell.find_first_not_of(' ')));
            out.back().erase(out.back().find_last_not_of(' ') + 1);
            cell.clear();
        } else {
            cell += row[i];
        }
    }
    return out;
}

// "`b` `p`", "`` n` ``" -> labels.
std::vector<std::string> code_spans(const std::string& cell) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < cell.size();) {
        if (cell.compare(i, 3, "`` ") == 0) {
            std::size_t end = cell.find(" ``", i + 3);
            out.push_back(cell.substr(i + 3, end - i - 3));
            i = end + 3;
        } else if (cell[i] == '`') {
            std::size_t end = cell.find('`', i + 1);
            out.push_back(cell.substr(i + 1, end - i - 1));
            i = end + 1;
        } else {
            ++i;
        }
    }
    return out;
}

void expect_row(PhoneSet set, const std::string& phone, const std::string& steps_cell,
                const std::string& class_cell, double share_tolerance) {
    std::optional<PhoneMouth> m = phone_mouth(set, phone);
    ASSERT_TRUE(m) << phone;
    std::vector<std::string> items;
    for (std::size_t pos = 0;;) {
        std::size_t arrow = steps_cell.find(" → ", pos);
        items.push_back(steps_cell.substr(pos, arrow == std::string::npos ? arrow : arrow - pos));
        if (arrow == std::string::npos) break;
        pos = arrow + std::string(" → ").size();
    }
    ASSERT_EQ(items.size(), m->steps.size()) << phone << ": " << steps_cell;
    for (std::size_t k = 0; k < items.size(); ++k) {
        std::istringstream in(items[k]);
        std::string viseme;
        in >> viseme;
        EXPECT_EQ(find_viseme(viseme), m->steps[k].viseme) << phone << ": " << steps_cell;
        double share = 100, amplitude = 1;
        for (std::string w; in >> w;) {
            if (w == "%") continue;
            if (w.rfind("×", 0) == 0)
                amplitude = std::stod(w.substr(std::string("×").size()));
            else
                share = std::stod(w);
        }
        EXPECT_NEAR(m->steps[k].share * 100, share, share_tolerance) << phone << ": " << steps_cell;
        EXPECT_DOUBLE_EQ(m->steps[k].amplitude, amplitude) << phone << ": " << steps_cell;
    }
    std::string cls = class_cell.substr(0, class_cell.find(','));
    EXPECT_EQ(find_phone_class(cls), m->phone_class) << phone;
    EXPECT_EQ(class_cell.find("transparent") != std::string::npos, m->transparent) << phone;
    EXPECT_EQ(class_cell.find("unreleased") != std::string::npos, m->unreleased) << phone;
}

TEST(Docs, PhoneSetTablesListWhatEachPhoneDoes) {
    std::ifstream in(std::string(FAPGEN_DOCS) + "/phone-sets.md");
    ASSERT_TRUE(in);
    std::optional<PhoneSet> set;
    std::vector<PhoneSet> finals = {PhoneSet::jyutping, PhoneSet::pinyin};
    std::size_t finals_seen = 0, rows = 0;
    std::vector<PhoneSet> documented;
    std::map<PhoneSet, std::set<std::string>> listed;
    bool in_tables = false;
    for (std::string line; std::getline(in, line);) {
        if (line == "## The tables") in_tables = true;
        if (!in_tables) continue;
        if (line.rfind("### ", 0) == 0) {
            set.reset();
            std::size_t tick = line.rfind('`', line.size() - 2);
            if (tick != std::string::npos && line.back() == '`')
                set = find_phone_set(line.substr(tick + 1, line.size() - tick - 2));
            if (set) documented.push_back(*set);
            continue;
        }
        if (line.rfind("| final |", 0) == 0) set = finals[finals_seen++];
        if (!set || line.rfind("| `", 0) != 0) continue;
        std::vector<std::string> c = cells(line);
        ASSERT_EQ(c.size(), 3u) << line;
        for (const std::string& phone : code_spans(c[0])) {
            expect_row(*set, phone, c[1], c[2], finals_seen > 0 ? 0.06 : 0.6);
            listed[*set].insert(phone);
            ++rows;
        }
    }
    EXPECT_EQ(documented.size(), kPhoneSetCount);
    EXPECT_EQ(finals_seen, 2u);
    EXPECT_GT(rows, 300u);
    // every phone of every inventory is in the docs
    for (PhoneSet s : documented)
        for (const std::string& phone : phone_inventory(s))
            EXPECT_TRUE(listed[s].contains(phone)) << phone_set_info(s).key << " '" << phone << "'";
}

// ---- what the tables say about particular phones ----------------------------------------------

std::vector<Viseme> visemes_of(PhoneSet set, std::string_view phone) {
    std::vector<Viseme> out;
    if (auto m = mouth(set, phone))
        for (const VisemeStep& s : m->steps)
            out.push_back(s.viseme);
    return out;
}

TEST(Tables, BilabialInitialsAndFinalsClose) {
    const FrameClock clock{25};
    for (auto [syllable, language] : {std::pair{"baa1", Language::yue},
                                      {"paa1", Language::yue},
                                      {"maa1", Language::yue},
                                      {"ba1", Language::cmn},
                                      {"pa4", Language::cmn},
                                      {"ma3", Language::cmn}}) {
        auto parts = split_syllable_phones(syllable, language, {0, 2200000}, clock);
        PhoneSet set = language == Language::yue ? PhoneSet::jyutping : PhoneSet::pinyin;
        EXPECT_EQ(visemes_of(set, parts.front().value), std::vector<Viseme>{Viseme::pbm})
            << syllable;
        EXPECT_EQ(mouth(set, parts.front().value)->phone_class, PhoneClass::bilabial);
    }
    for (std::string_view syllable : {"sap1", "saam1", "gap3", "sim2"}) {
        auto parts = split_syllable_phones(syllable, Language::yue, {0, 2200000}, clock);
        EXPECT_EQ(visemes_of(PhoneSet::jyutping, parts.back().value),
                  std::vector<Viseme>{Viseme::pbm})
            << syllable;
        EXPECT_EQ(visemes_of(PhoneSet::jyutping, syllable).back(), Viseme::pbm) << syllable;
    }
    auto sap = split_syllable_phones("sap1", Language::yue, {0, 2200000}, clock);
    EXPECT_EQ(sap.back().value, "-p");
    EXPECT_TRUE(mouth(PhoneSet::jyutping, "-p")->unreleased);
    EXPECT_TRUE(mouth(PhoneSet::jyutping, "sat1")->unreleased);
    EXPECT_FALSE(mouth(PhoneSet::jyutping, "p")->unreleased); // the initial is released
    EXPECT_EQ(visemes_of(PhoneSet::jyutping, "-t"), std::vector<Viseme>{Viseme::td});
    EXPECT_EQ(visemes_of(PhoneSet::jyutping, "-k"), std::vector<Viseme>{Viseme::kg});
}

TEST(Tables, FIsLabiodentalEverywhere) {
    for (auto [set, phone] : {std::pair{PhoneSet::jyutping, "f"},
                              {PhoneSet::pinyin, "f"},
                              {PhoneSet::espeak_yue, "f"},
                              {PhoneSet::espeak_cmn, "f"},
                              {PhoneSet::xsampa, "f"},
                              {PhoneSet::xsampa, "v"},
                              {PhoneSet::arpabet, "F"},
                              {PhoneSet::arpabet, "v"},
                              {PhoneSet::polly, "f"},
                              {PhoneSet::azure, "18"}}) {
        EXPECT_EQ(visemes_of(set, phone), std::vector<Viseme>{Viseme::fv}) << phone;
        EXPECT_EQ(mouth(set, phone)->phone_class, PhoneClass::labiodental) << phone;
    }
}

TEST(Tables, SequencesAndReducedVowels) {
    // "ong" is o over 65 %, then kg
    auto ong = mouth(PhoneSet::jyutping, "ong");
    ASSERT_EQ(ong->steps.size(), 2u);
    EXPECT_EQ(ong->steps[0].viseme, Viseme::o);
    EXPECT_NEAR(ong->steps[0].share, 0.65, 0.001);
    EXPECT_EQ(ong->steps[1].viseme, Viseme::kg);
    // the reduced [a] at 70 %, the apical vowel at 60 %
    EXPECT_DOUBLE_EQ(mouth(PhoneSet::jyutping, "a")->steps[0].amplitude, 0.7);
    EXPECT_DOUBLE_EQ(mouth(PhoneSet::pinyin, "-i")->steps[0].amplitude, 0.6);
    EXPECT_DOUBLE_EQ(mouth(PhoneSet::espeak_cmn, "i.")->steps[0].amplitude, 0.6);
    EXPECT_DOUBLE_EQ(mouth(PhoneSet::espeak_cmn, "@")->steps[0].amplitude, 0.7);
    // Pinyin triphthong iao: i a u by 25/45/30
    auto iao = mouth(PhoneSet::pinyin, "iao");
    ASSERT_EQ(iao->steps.size(), 3u);
    EXPECT_EQ(visemes_of(PhoneSet::pinyin, "iao"),
              (std::vector<Viseme>{Viseme::i, Viseme::aa, Viseme::u}));
    EXPECT_NEAR(iao->steps[0].share, 0.25, 0.001);
    EXPECT_NEAR(iao->steps[1].share, 0.45, 0.001);
    // Pinyin zh ch sh r j q x are protruded, z c s are not
    for (std::string_view p : {"zh", "ch", "sh", "r", "j", "q", "x"})
        EXPECT_EQ(visemes_of(PhoneSet::pinyin, p), std::vector<Viseme>{Viseme::ch}) << p;
    for (std::string_view p : {"z", "c", "s"})
        EXPECT_EQ(visemes_of(PhoneSet::pinyin, p), std::vector<Viseme>{Viseme::sz}) << p;
    // h is transparent in Cantonese; gw rounds from the velar
    EXPECT_TRUE(mouth(PhoneSet::jyutping, "h")->transparent);
    EXPECT_EQ(mouth(PhoneSet::jyutping, "h")->phone_class, PhoneClass::glottal);
    EXPECT_EQ(visemes_of(PhoneSet::jyutping, "gw"), (std::vector<Viseme>{Viseme::kg, Viseme::u}));
    // a whole syllable with h: the h shows the vowel after it
    EXPECT_EQ(visemes_of(PhoneSet::jyutping, "haa1"),
              (std::vector<Viseme>{Viseme::aa, Viseme::aa}));
}

// ---- choosing the set -------------------------------------------------------------------------

std::vector<Phone> phones_of(std::string_view labels) {
    std::vector<Phone> out;
    for (const std::string& l : words(labels))
        out.push_back({l, {}, 0});
    return out;
}

TEST(ChoosePhoneSet, FromTheOriginAndTheLabels) {
    auto none = phones_of("");
    EXPECT_EQ(choose_phone_set({"polly"}, Language::yue, none), PhoneSet::polly);
    EXPECT_EQ(choose_phone_set({"azure"}, Language::cmn, none), PhoneSet::azure);
    EXPECT_EQ(choose_phone_set({"romanisation"}, Language::yue, none), PhoneSet::jyutping);
    EXPECT_EQ(choose_phone_set({"romanisation"}, Language::cmn, none), PhoneSet::pinyin);
    // espeak-ng's yue phonemes: N and the unit aang are espeak-only
    EXPECT_EQ(choose_phone_set({"htk"}, Language::yue, phones_of("sil N 'aang4 t 'aai3 _|")),
              PhoneSet::espeak_yue);
    // plain Jyutping with tone digits: finals espeak-ng writes apart
    EXPECT_EQ(choose_phone_set({"textgrid"}, Language::yue, phones_of("h aak3 j yun4")),
              PhoneSet::jyutping);
    // labels Jyutping and espeak-ng share: espeak-ng comes first
    EXPECT_EQ(choose_phone_set({"textgrid"}, Language::yue, phones_of("t aai3 s aa1 n")),
              PhoneSet::espeak_yue);
    // X-SAMPA
    EXPECT_EQ(choose_phone_set({"htk"}, Language::yue, phones_of("t_h a: i p_h I N")),
              PhoneSet::xsampa);
    // ARPAbet with stress
    EXPECT_EQ(choose_phone_set({"textgrid"}, Language::yue, phones_of("T AY1 P IH1 NG")),
              PhoneSet::arpabet);
    // espeak-ng cmn-latn-pinyin
    EXPECT_EQ(choose_phone_set({"htk"}, Language::cmn, phones_of("th 'ai51 s. w 'ei21")),
              PhoneSet::espeak_cmn);
    // labels every candidate maps: the format's preference decides
    auto shared = phones_of("t m");
    EXPECT_EQ(choose_phone_set({"pho"}, Language::yue, shared), PhoneSet::xsampa);
    EXPECT_EQ(choose_phone_set({"festival"}, Language::yue, shared), PhoneSet::arpabet);
    EXPECT_EQ(choose_phone_set({"htk"}, Language::yue, shared), PhoneSet::espeak_yue);
}

// ---- mouth shapes -----------------------------------------------------------------------------

constexpr Ticks kMs = kTicksPerMillisecond;

Utterance utterance(std::vector<std::tuple<Ticks, Ticks, std::string>> phones, Ticks end) {
    Utterance u;
    std::size_t line = 1;
    for (auto& [start, stop, label] : phones)
        u.phones.push_back({start, stop}, Phone{label, {"u.lab", line++, 7}, 0});
    u.end = end;
    u.phone_origin = {"htk"};
    return u;
}

void expect_tiles(const Timeline<MouthShape>& shapes, Ticks end) {
    ASSERT_FALSE(shapes.empty());
    EXPECT_EQ(shapes.front().start(), 0);
    EXPECT_EQ(shapes.back().end(), end);
    for (std::size_t k = 1; k < shapes.size(); ++k)
        EXPECT_EQ(shapes[k].start(), shapes[k - 1].end()) << k;
    for (const auto& s : shapes)
        EXPECT_LT(s.start(), s.end());
}

TEST(MouthShapes, TileTheUtteranceWithPausesInTheGaps) {
    Utterance u = utterance({{100 * kMs, 150 * kMs, "p"},
                             {150 * kMs, 350 * kMs, "aai"},
                             {400 * kMs, 450 * kMs, "h"},
                             {450 * kMs, 600 * kMs, "o"}},
                            800 * kMs);
    auto shapes = mouth_shapes(u, PhoneSet::espeak_yue, {}, false);
    expect_tiles(shapes, 800 * kMs);
    // 0-100 pause, p, aa, i, pause, h (as o), o, pause
    ASSERT_EQ(shapes.size(), 8u);
    EXPECT_EQ(shapes[0].value.phone_class, PhoneClass::pause);
    EXPECT_EQ(shapes[0].value.phone, MouthShape::kNoPhone);
    EXPECT_EQ(shapes[1].value.viseme, Viseme::pbm);
    EXPECT_EQ(shapes[1].value.phone, 0u);
    EXPECT_EQ(shapes[2].value.viseme, Viseme::aa);
    EXPECT_EQ(shapes[2].time, (Interval{150 * kMs, 270 * kMs})); // 60 % of 200 ms
    EXPECT_EQ(shapes[3].value.viseme, Viseme::i);
    EXPECT_EQ(shapes[3].value.phone, 1u);
    EXPECT_EQ(shapes[4].value.viseme, Viseme::sil);
    EXPECT_EQ(shapes[4].time, (Interval{350 * kMs, 400 * kMs}));
    EXPECT_EQ(shapes[5].value.viseme, Viseme::o); // h takes the next shape
    EXPECT_EQ(shapes[5].value.phone_class, PhoneClass::glottal);
    EXPECT_EQ(shapes[5].value.phone, 2u);
    EXPECT_EQ(shapes[6].value.viseme, Viseme::o);
    EXPECT_EQ(shapes[7].time, (Interval{600 * kMs, 800 * kMs}));
    // same input, same shapes
    auto again = mouth_shapes(u, PhoneSet::espeak_yue, {}, false);
    EXPECT_EQ(again.items(), shapes.items());
}

TEST(MouthShapes, UnknownPhoneWarnsAtItsLocationOrThrowsWhenStrict) {
    Utterance u =
        utterance({{0, 100 * kMs, "t"}, {100 * kMs, 200 * kMs, "qq"}, {200 * kMs, 300 * kMs, "aa"}},
                  300 * kMs);
    std::vector<Diagnostic> warnings;
    auto shapes = mouth_shapes(
        u, PhoneSet::jyutping, [&](const Diagnostic& d) { warnings.push_back(d); }, false);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].severity, Severity::warning);
    EXPECT_EQ(warnings[0].code, "unknown-phone");
    EXPECT_EQ(warnings[0].where.file, "u.lab");
    EXPECT_EQ(warnings[0].where.line, 2u);
    EXPECT_EQ(warnings[0].where.column, 7u);
    EXPECT_NE(warnings[0].message.find("'qq'"), std::string::npos) << warnings[0].message;
    EXPECT_NE(warnings[0].message.find("jyutping"), std::string::npos) << warnings[0].message;
    EXPECT_NE(render(warnings[0]).find("u.lab:2:7: warning: "), std::string::npos);
    ASSERT_EQ(shapes.size(), 3u);
    EXPECT_EQ(shapes[1].value.viseme, Viseme::sil); // neutral, weak
    EXPECT_EQ(shapes[1].value.phone_class, PhoneClass::tongue);
    EXPECT_EQ(shapes[1].value.phone, 1u);
    try {
        mouth_shapes(u, PhoneSet::jyutping, {}, true);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.diagnostic().code, "unknown-phone");
        EXPECT_NE(std::string(e.what()).find("u.lab:2:7: error: "), std::string::npos) << e.what();
    }
}

TEST(MouthShapes, EmptyUtteranceIsOnePause) {
    Utterance u;
    u.end = 500 * kMs;
    auto shapes = mouth_shapes(u, PhoneSet::jyutping, {}, true);
    ASSERT_EQ(shapes.size(), 1u);
    EXPECT_EQ(shapes[0].value, MouthShape{});
    EXPECT_EQ(shapes[0].time, (Interval{0, 500 * kMs}));
}

// ---- splitting syllables ----------------------------------------------------------------------

TEST(SplitSyllable, NominalInitialsAtTheReferenceSyllable) {
    const FrameClock clock{25};
    const Interval ref{1000 * kMs, 1220 * kMs};
    // gwong2 at 220 ms: g 40 ms, w 40 ms, then o 65 % and ng 35 % of the 140 ms final
    auto gwong = split_syllable_phones("gwong2", Language::yue, ref, clock);
    ASSERT_EQ(gwong.size(), 4u);
    EXPECT_EQ(gwong[0], (Timed<std::string>{{1000 * kMs, 1040 * kMs}, "g"}));
    EXPECT_EQ(gwong[1], (Timed<std::string>{{1040 * kMs, 1080 * kMs}, "w"}));
    EXPECT_EQ(gwong[2], (Timed<std::string>{{1080 * kMs, 1171 * kMs}, "o"}));
    EXPECT_EQ(gwong[3], (Timed<std::string>{{1171 * kMs, 1220 * kMs}, "ng"}));
    // aspirated stop 70, affricate 70, nasal 70, lateral 60, glide 50; fricatives (90) and
    // aspirated affricates (100) meet the cap, 40 % of 220 ms = 88 ms
    for (auto [syllable, ms] : {std::pair{"taa1", 70},
                                {"saa1", 88},
                                {"zaa1", 70},
                                {"caa1", 88},
                                {"maa1", 70},
                                {"laa1", 60},
                                {"jaa1", 50},
                                {"daa1", 40}}) {
        auto parts = split_syllable_phones(syllable, Language::yue, ref, clock);
        EXPECT_EQ(parts[0].time.duration(), ms * kMs) << syllable;
    }
    for (auto [syllable, ms] : {std::pair{"ri4", 70},
                                {"shi4", 88},
                                {"zhi1", 70},
                                {"chi1", 88},
                                {"qi1", 88},
                                {"xi1", 88},
                                {"bi1", 40}}) {
        auto parts = split_syllable_phones(syllable, Language::cmn, ref, clock);
        EXPECT_EQ(parts[0].time.duration(), ms * kMs) << syllable;
    }
    // sap1: s 88 ms, then a and the unreleased -p over 30 % of the 132 ms final
    auto sap = split_syllable_phones("sap1", Language::yue, ref, clock);
    ASSERT_EQ(sap.size(), 3u);
    EXPECT_EQ(sap[2].value, "-p");
    EXPECT_EQ(sap[2].time.duration(), 396000);
    // Pinyin medial: zhuang = zh, u 25 %, then a and ng 65/35 of the rest
    auto zhuang = split_syllable_phones("zhuang1", Language::cmn, ref, clock);
    ASSERT_EQ(zhuang.size(), 4u);
    EXPECT_EQ(zhuang[1].value, "u");
    EXPECT_EQ(zhuang[1].time.duration(), 375000); // 25 % of 150 ms
    // a null initial: the final takes the whole syllable
    auto oi = split_syllable_phones("oi3", Language::yue, ref, clock);
    EXPECT_EQ(oi.front().start(), ref.start);
    EXPECT_EQ(oi.front().value, "o");
}

TEST(SplitSyllable, ScalingIsClamped) {
    const FrameClock clock{25};
    auto initial_ms = [&](Ticks syllable_ms) {
        auto parts = split_syllable_phones("taa1", Language::yue, {0, syllable_ms * kMs}, clock);
        return static_cast<double>(parts[0].time.duration()) / static_cast<double>(kMs);
    };
    EXPECT_DOUBLE_EQ(initial_ms(220), 70);
    EXPECT_DOUBLE_EQ(initial_ms(440), 84); // scale clamped at 1.2
    EXPECT_DOUBLE_EQ(initial_ms(2000), 84);
    EXPECT_DOUBLE_EQ(initial_ms(110), 42); // 0.5 -> 0.6 (capped at 44 ms: not reached)
    EXPECT_DOUBLE_EQ(initial_ms(176), 56); // 0.8
    EXPECT_DOUBLE_EQ(initial_ms(80), 32);  // 0.6 x 70 = 42 ms, capped at 40 % of 80 ms
}

TEST(SplitSyllable, PartsTileInitialsStayShortAndBilabialsLastAFrame) {
    std::vector<std::pair<std::string, Language>> syllables;
    for (const std::string& i : words(std::string(kJyutpingInitials) + " _"))
        for (const std::string& f : words("aa ong aap eoi i yun"))
            syllables.push_back({(i == "_" ? "" : i) + f + "3", Language::yue});
    for (const std::string& s : words(kPinyinSyllables))
        syllables.push_back({s + "1", Language::cmn});
    for (int fps : {25, 30, 60, 100})
        for (Ticks ms : {50, 80, 100, 150, 220, 300, 500, 900})
            for (const auto& [syllable, language] : syllables) {
                const FrameClock clock{fps};
                const Interval time{123457, 123457 + ms * kMs + 3};
                auto parts = split_syllable_phones(syllable, language, time, clock);
                ASSERT_FALSE(parts.empty());
                EXPECT_EQ(parts.front().start(), time.start) << syllable;
                EXPECT_EQ(parts.back().end(), time.end) << syllable;
                for (std::size_t k = 1; k < parts.size(); ++k)
                    EXPECT_EQ(parts[k].start(), parts[k - 1].end()) << syllable;
                for (const auto& p : parts)
                    EXPECT_GT(p.time.duration(), 0) << syllable;
                // the initial: parts before the final (gw and kw have two)
                std::string base = syllable.substr(0, syllable.size() - 1);
                std::size_t initial_parts = 0;
                if (language == Language::yue) {
                    for (const std::string& i : words(kJyutpingInitials))
                        if (base.starts_with(i) && base.size() > i.size())
                            initial_parts = std::max<std::size_t>(
                                initial_parts, i.size() == 2 && i[1] == 'w' ? 2 : 1);
                } else {
                    for (const std::string& i :
                         words("b p m f d t n l g k h j q x zh ch sh r z c s"))
                        if (base.starts_with(i)) initial_parts = 1;
                }
                Ticks initial = 0;
                for (std::size_t k = 0; k < initial_parts; ++k)
                    initial += parts[k].time.duration();
                const auto duration = static_cast<double>(time.duration());
                EXPECT_LE(static_cast<double>(initial), 0.4 * duration)
                    << syllable << " " << ms << " ms";
                const char first = base[0];
                const Ticks frame = kTicksPerSecond / fps;
                if ((first == 'b' || first == 'p' || first == 'm') &&
                    0.4 * duration >= static_cast<double>(frame)) {
                    EXPECT_GE(initial, frame) << syllable << " " << ms << " ms at " << fps;
                }
                // deterministic
                EXPECT_EQ(split_syllable_phones(syllable, language, time, clock), parts);
            }
}

// The bundled example's syllable timing, split and shaped as the lip layer sees it.
TEST(SplitSyllable, TheExampleSplitsIntoMappedPartsAndShapes) {
    std::ifstream in(std::string(FAPGEN_EXAMPLES) + "/victoria-peak.txt");
    Timing timing = read_timing(in, "victoria-peak.txt", std::string_view("audacity"));
    Utterance u;
    u.phone_origin = {"romanisation"};
    std::size_t syllable = 0;
    for (const TimedSegment& s : timing.segments) {
        u.end = std::max(u.end, s.time.end);
        if (is_silence_label(s.label)) continue;
        for (auto& part : split_syllable_phones(s.label, Language::yue, {s.time.start, s.time.end},
                                                FrameClock{25}))
            u.phones.push_back(part.time, Phone{part.value, s.where, syllable});
        ++syllable;
    }
    ASSERT_EQ(syllable, 28u);
    u.language = Language::yue;
    const PhoneSet set = choose_phone_set(u);
    EXPECT_EQ(set, PhoneSet::jyutping);
    std::vector<Diagnostic> warnings;
    auto shapes = mouth_shapes(
        u, set, [&](const Diagnostic& d) { warnings.push_back(d); }, true);
    EXPECT_TRUE(warnings.empty());
    expect_tiles(shapes, 7410 * kMs);
    auto viseme_at = [&](Ticks t) { return shapes.find(t)->value.viseme; };
    EXPECT_EQ(viseme_at(520 * kMs), Viseme::pbm);  // ping4 at 0.51 s opens with p
    EXPECT_EQ(viseme_at(3010 * kMs), Viseme::sz);  // sing3 at 3.0 s
    EXPECT_EQ(viseme_at(6690 * kMs), Viseme::pbm); // bei2 at 6.68 s
    // ham3 at 5.38 s: h shows the reduced vowel after it, and stays weak...
    EXPECT_EQ(viseme_at(5390 * kMs), Viseme::aa);
    EXPECT_EQ(shapes.find(5390 * kMs)->value.amplitude, 0.7);
    EXPECT_EQ(shapes.find(5390 * kMs)->value.phone_class, PhoneClass::glottal);
    EXPECT_EQ(viseme_at(5610 * kMs), Viseme::pbm); // ...and ends closed on -m
    EXPECT_EQ(viseme_at(5200 * kMs), Viseme::fv);  // fu2 at 5.19 s
    EXPECT_EQ(viseme_at(1230 * kMs), Viseme::sil); // the pause at 1.2-1.26 s
    EXPECT_EQ(viseme_at(6490 * kMs), Viseme::sz);  // zit3 at 6.48 s
    EXPECT_EQ(viseme_at(6670 * kMs), Viseme::td);  // ...ends on the unreleased -t
}

TEST(SplitSyllable, NotOfTheRomanisationIsOnePart) {
    auto parts = split_syllable_phones("hello", Language::cmn, {0, 2000000}, FrameClock{25});
    ASSERT_EQ(parts.size(), 1u);
    EXPECT_EQ(parts[0].value, "hello");
    EXPECT_EQ(parts[0].time, (Interval{0, 2000000}));
}

} // namespace
} // namespace fapgen::synth::lips
