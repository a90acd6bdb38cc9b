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
                    0 unfrozen SHIP 0a36a2f4d0a2b4e1
                    790 tow_attached - 1b91ecb09bdfe606
                    790 unfrozen PAYLOAD 1b91ecb09bdfe606
                    1728 win - 8016bd5c41642c55
                    1728 tow_broken LEVEL_WON 8016bd5c41642c55
                    1878 level_complete level1 88201fb960ff6465
                    1878 level_started level2 88201fb960ff6465
                    end 1889 4a551ace88493ab2
                    """),
                Arguments.of("level1-crash", """
                    0 unfrozen SHIP d530299b398af1d2
                    175 crash SHIP/WALLS 44990526244e4aa4
                    175 debris_spawned SHIP/6 44990526244e4aa4
                    401 respawn - 6417ee248ac95973
                    end 452 82eacdaf71c150eb
                    """),
                Arguments.of("level1-lose", """
                    0 unfrozen SHIP 0a36a2f4d0a2b4e1
                    790 tow_attached - 1b91ecb09bdfe606
                    790 unfrozen PAYLOAD 1b91ecb09bdfe606
                    1065 tow_broken PAYLOAD_CRASHED d8e57f3552406589
                    1065 crash PAYLOAD/WALLS d8e57f3552406589
                    1065 debris_spawned PAYLOAD/6 d8e57f3552406589
                    1087 crash SHIP/WALLS 9362864188a3038a
                    1087 debris_spawned SHIP/6 9362864188a3038a
                    1345 respawn - 88da3acb5a0ae497
                    end 1396 56d08bcf2770f8bb
                    """),
                Arguments.of("level2-complete", """
                    0 unfrozen SHIP d6b87b5b52f398e2
                    1531 tow_attached - cb8d49f8f105ae4d
                    1531 unfrozen PAYLOAD cb8d49f8f105ae4d
                    3232 win - ad1a7fdcb0c3c168
                    3232 tow_broken LEVEL_WON ad1a7fdcb0c3c168
                    3382 level_complete level2 88201fb960ff6465
                    3382 level_started level3 88201fb960ff6465
                    end 3393 0acc700f4f4b6e6a
                    """),
                Arguments.of("level2-crash", """
                    0 unfrozen SHIP 3bd3ce2d380572f1
                    273 crash SHIP/WALLS 00c5256762bd158c
                    273 debris_spawned SHIP/6 00c5256762bd158c
                    401 respawn - c49df8e406dccbd8
                    end 452 acefc94544dfe3b1
                    """),
                Arguments.of("level2-lose", """
                    0 unfrozen SHIP d6b87b5b52f398e2
                    1531 tow_attached - cb8d49f8f105ae4d
                    1531 unfrozen PAYLOAD cb8d49f8f105ae4d
                    1826 tow_broken PAYLOAD_CRASHED 62689c5afdb64b02
                    1826 crash PAYLOAD/WALLS 62689c5afdb64b02
                    1826 debris_spawned PAYLOAD/6 62689c5afdb64b02
                    1846 crash SHIP/WALLS 990f357057cbca14
                    1846 debris_spawned SHIP/6 990f357057cbca14
                    2086 respawn - 8765a530d8b0027f
                    end 2137 ca65ebc132abf521
                    """),
                Arguments.of("level3-complete", """
                    0 unfrozen SHIP 0117a039fae7ff12
                    162 interlude_shown descent 8fadaad142faa5f3
                    554 interlude_shown tunnel cde4064015d5bf1c
                    1110 interlude_shown well 64f052b4564ad390
                    1655 interlude_shown gallery b5cef745f7d86d6f
                    2230 interlude_shown vault 54da1d03301f98c1
                    2751 tow_attached - 3fcfba398cb4232a
                    2751 unfrozen PAYLOAD 3fcfba398cb4232a
                    6229 win - f767fe81959c6485
                    6229 tow_broken LEVEL_WON f767fe81959c6485
                    6379 level_complete level3 ff5a8e5c1503afc9
                    6379 game_complete - ff5a8e5c1503afc9
                    end 6390 6d09312d4c4bd633
                    """),
                Arguments.of("level3-crash", """
                    0 unfrozen SHIP 0dd9d5b6127be71d
                    166 interlude_shown descent 01a151d952c38429
                    253 crash SHIP/WALLS b0a17d6d00eab603
                    253 debris_spawned SHIP/6 b0a17d6d00eab603
                    401 respawn - ad2a99161183ea68
                    end 452 174ceb4b8f3a0a3e
                    """),
                Arguments.of("level3-lose", """
                    0 unfrozen SHIP 0117a039fae7ff12
                    162 interlude_shown descent 8fadaad142faa5f3
                    554 interlude_shown tunnel cde4064015d5bf1c
                    1110 interlude_shown well 64f052b4564ad390
                    1655 interlude_shown gallery b5cef745f7d86d6f
                    2230 interlude_shown vault 54da1d03301f98c1
                    2751 tow_attached - 3fcfba398cb4232a
                    2751 unfrozen PAYLOAD 3fcfba398cb4232a
                    3044 tow_broken PAYLOAD_CRASHED 4d468a98a38f78a7
                    3044 crash PAYLOAD/WALLS 4d468a98a38f78a7
                    3044 debris_spawned PAYLOAD/6 4d468a98a38f78a7
                    3064 crash SHIP/WALLS 82c0b58270b7c8f4
                    3064 debris_spawned SHIP/6 82c0b58270b7c8f4
                    3306 respawn - 67c0c88ee9c7067c
                    end 3357 8c357e1f12a4bb2f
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
