package spacetow.game;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import spacetow.input.InputScript;

/**
 * The fixture scripts under {@code fixtures/inputs/}, replayed headless from their level with seed
 * 1: for each level one that completes it, one that crashes the ship, and one that tows the
 * payload and then loses it. Every event (fuel use aside) is pinned to its update number together
 * with the state hash after that update, and so is the final state.
 *
 * <p>A physics change moves these on purpose; re-pin by replacing the expected transcript with the
 * printed actual one after checking the new events still tell the same story.
 */
class LevelScriptsTest {
    static Stream<Arguments> scripts() {
        return Stream.of(
                Arguments.of("level1-complete", """
                    0 unfrozen SHIP 41882412935b1fe9
                    790 tow_attached - 8987d50cb39a97f6
                    790 unfrozen PAYLOAD 8987d50cb39a97f6
                    1728 win - 8160f83c8a9e7472
                    1728 tow_broken LEVEL_WON 8160f83c8a9e7472
                    1878 level_complete level1 88201fb960ff6465
                    1878 level_started level2 88201fb960ff6465
                    end 1889 4a551ace88493ab2
                    """),
                Arguments.of("level1-crash", """
                    0 unfrozen SHIP d530299b398af1d2
                    175 crash SHIP/WALLS 0d9a7381e561859f
                    175 debris_spawned SHIP/6 0d9a7381e561859f
                    401 respawn - 2fc293358642f3e2
                    end 452 a5877fa488622155
                    """),
                Arguments.of("level1-lose", """
                    0 unfrozen SHIP 41882412935b1fe9
                    790 tow_attached - 8987d50cb39a97f6
                    790 unfrozen PAYLOAD 8987d50cb39a97f6
                    1065 tow_broken PAYLOAD_CRASHED ad59fde3bdc5a60c
                    1065 crash PAYLOAD/WALLS ad59fde3bdc5a60c
                    1065 debris_spawned PAYLOAD/6 ad59fde3bdc5a60c
                    1087 crash SHIP/WALLS c2407298ed7b5455
                    1087 debris_spawned SHIP/6 c2407298ed7b5455
                    1345 respawn - 097722b31cffb751
                    end 1396 a308b42aad45682b
                    """),
                Arguments.of("level2-complete", """
                    0 unfrozen SHIP f39fdfaa2596c712
                    1531 tow_attached - 111e52e7606fa14b
                    1531 unfrozen PAYLOAD 111e52e7606fa14b
                    3232 win - 66f197071b16f767
                    3232 tow_broken LEVEL_WON 66f197071b16f767
                    3382 level_complete level2 88201fb960ff6465
                    3382 level_started level3 88201fb960ff6465
                    end 3393 0acc700f4f4b6e6a
                    """),
                Arguments.of("level2-crash", """
                    0 unfrozen SHIP 3bd3ce2d380572f1
                    273 crash SHIP/WALLS 54572aa9ee3cfd42
                    273 debris_spawned SHIP/6 54572aa9ee3cfd42
                    401 respawn - 2db48865286a803f
                    end 452 b94d9947cf3366eb
                    """),
                Arguments.of("level2-lose", """
                    0 unfrozen SHIP f39fdfaa2596c712
                    1531 tow_attached - 111e52e7606fa14b
                    1531 unfrozen PAYLOAD 111e52e7606fa14b
                    1826 tow_broken PAYLOAD_CRASHED 562e396780ba57a5
                    1826 crash PAYLOAD/WALLS 562e396780ba57a5
                    1826 debris_spawned PAYLOAD/6 562e396780ba57a5
                    1846 crash SHIP/WALLS 57ddadf24183e64c
                    1846 debris_spawned SHIP/6 57ddadf24183e64c
                    2086 respawn - 1f7876bb9b4eef26
                    end 2137 37ea974bd0aa367d
                    """),
                Arguments.of("level3-complete", """
                    0 unfrozen SHIP 4cb53e929bad9722
                    162 interlude_shown descent 0204cd8ea5d898da
                    554 interlude_shown tunnel cde4064015d5bf1c
                    1110 interlude_shown well a2affa9a74752381
                    1655 interlude_shown gallery 7c9d568a14e26824
                    2230 interlude_shown vault 54da1d03301f98c1
                    2751 tow_attached - 6ff2bd6ad00ac275
                    2751 unfrozen PAYLOAD 6ff2bd6ad00ac275
                    6229 win - 60f33bed4a0ff4dd
                    6229 tow_broken LEVEL_WON 60f33bed4a0ff4dd
                    6379 level_complete level3 9e78d731ef6bdb25
                    6379 game_complete - 9e78d731ef6bdb25
                    end 6390 e35a0c1f7720979e
                    """),
                Arguments.of("level3-crash", """
                    0 unfrozen SHIP 0dd9d5b6127be71d
                    166 interlude_shown descent a4aacce25bf32aaa
                    253 crash SHIP/WALLS e055a97806898e8d
                    253 debris_spawned SHIP/6 e055a97806898e8d
                    401 respawn - cfaef86b8424f3f4
                    end 452 73b85fb9c92057e1
                    """),
                Arguments.of("level3-lose", """
                    0 unfrozen SHIP 4cb53e929bad9722
                    162 interlude_shown descent 0204cd8ea5d898da
                    554 interlude_shown tunnel cde4064015d5bf1c
                    1110 interlude_shown well a2affa9a74752381
                    1655 interlude_shown gallery 7c9d568a14e26824
                    2230 interlude_shown vault 54da1d03301f98c1
                    2751 tow_attached - 6ff2bd6ad00ac275
                    2751 unfrozen PAYLOAD 6ff2bd6ad00ac275
                    3044 tow_broken PAYLOAD_CRASHED da8475c2cbae103f
                    3044 crash PAYLOAD/WALLS da8475c2cbae103f
                    3044 debris_spawned PAYLOAD/6 da8475c2cbae103f
                    3064 crash SHIP/WALLS c22c1ee310b0b449
                    3064 debris_spawned SHIP/6 c22c1ee310b0b449
                    3306 respawn - e17229b3da1d67da
                    end 3357 e1972c3ecceddc7f
                    """));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("scripts")
    void replaysToThePinnedEventsAndHashes(String name, String expected) throws IOException {
        Path file = Path.of(System.getProperty("spacetow.repo.root", ".."), "fixtures", "inputs", name + ".txt");
        int level = Integer.parseInt(name.substring("level".length(), name.indexOf('-'))) - 1;
        List<String> actual = Transcript.of(level, InputScript.read(file));
        String actualText = String.join("\n", actual) + "\n";
        if (!actualText.equals(expected)) {
            System.out.println(name + " actual transcript:\n" + actualText);
        }
        assertEquals(expected, actualText, name);
    }
}
