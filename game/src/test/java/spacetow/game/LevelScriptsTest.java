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
                    0 unfrozen SHIP 0f33b0bdb516a12c
                    790 tow_attached - e3c82918d193fe43
                    790 unfrozen PAYLOAD e3c82918d193fe43
                    1728 win - fc89ddd79f0b5f30
                    1728 tow_broken LEVEL_WON fc89ddd79f0b5f30
                    1878 level_complete level1 d9713223d0aaf119
                    1878 level_started level2 d9713223d0aaf119
                    end 1889 3abf9713c35448c9
                    """),
                Arguments.of("level1-crash", """
                    0 unfrozen SHIP 5554919d0a791bc2
                    175 crash SHIP/WALLS b107c0c27e80179c
                    175 debris_spawned SHIP/6 b107c0c27e80179c
                    401 respawn - 9173621b43b850a7
                    end 452 9dc5cd16d428a7e4
                    """),
                Arguments.of("level1-lose", """
                    0 unfrozen SHIP 0f33b0bdb516a12c
                    790 tow_attached - e3c82918d193fe43
                    790 unfrozen PAYLOAD e3c82918d193fe43
                    1065 tow_broken PAYLOAD_CRASHED 053124fab61cfc0e
                    1065 crash PAYLOAD/WALLS 053124fab61cfc0e
                    1065 debris_spawned PAYLOAD/6 053124fab61cfc0e
                    1087 crash SHIP/WALLS 8890ce12d2cb29ab
                    1087 debris_spawned SHIP/6 8890ce12d2cb29ab
                    1345 respawn - e0e36774a0971ae6
                    end 1396 51652fab2e7ec785
                    """),
                Arguments.of("level2-complete", """
                    0 unfrozen SHIP b637beeb3dfe87d3
                    1531 tow_attached - 2e240fbf1362a030
                    1531 unfrozen PAYLOAD 2e240fbf1362a030
                    3232 win - 3d905ae1624e0edc
                    3232 tow_broken LEVEL_WON 3d905ae1624e0edc
                    3382 level_complete level2 d9713223d0aaf119
                    3382 level_started level3 d9713223d0aaf119
                    end 3393 fa83e92b49fbde53
                    """),
                Arguments.of("level2-crash", """
                    0 unfrozen SHIP 430ab72ce0293b12
                    273 crash SHIP/WALLS e76f6544671c548f
                    273 debris_spawned SHIP/6 e76f6544671c548f
                    401 respawn - 8055e8c3cad49eca
                    end 452 e6dd39c7a541f814
                    """),
                Arguments.of("level2-lose", """
                    0 unfrozen SHIP b637beeb3dfe87d3
                    1531 tow_attached - 2e240fbf1362a030
                    1531 unfrozen PAYLOAD 2e240fbf1362a030
                    1826 tow_broken PAYLOAD_CRASHED 80e5bb8e93a65113
                    1826 crash PAYLOAD/WALLS 80e5bb8e93a65113
                    1826 debris_spawned PAYLOAD/6 80e5bb8e93a65113
                    1846 crash SHIP/WALLS ed53c1085ee7846f
                    1846 debris_spawned SHIP/6 ed53c1085ee7846f
                    2086 respawn - 223b7eefff0bb9e8
                    end 2137 ce77c43245684bcf
                    """),
                Arguments.of("level3-complete", """
                    0 unfrozen SHIP 0c470ca2ee83cc79
                    162 interlude_shown descent 9b5ae4f7e2ec9782
                    554 interlude_shown tunnel d0b1dc8f4d60a9a8
                    1110 interlude_shown well 7679fdbfda3937b8
                    1655 interlude_shown gallery 47c4ecb1aba33c1f
                    2230 interlude_shown vault 5fcf32b785b3d614
                    2751 tow_attached - d40eba98385f3959
                    2751 unfrozen PAYLOAD d40eba98385f3959
                    6229 win - 4da34e4393a38d67
                    6229 tow_broken LEVEL_WON 4da34e4393a38d67
                    6379 level_complete level3 7967631314cedd95
                    6379 game_complete - 7967631314cedd95
                    end 6390 a36c37029f159cd1
                    """),
                Arguments.of("level3-crash", """
                    0 unfrozen SHIP 1953a2fa4328a948
                    166 interlude_shown descent fc52c90802a0cafc
                    253 crash SHIP/WALLS c9587f98ee9a019d
                    253 debris_spawned SHIP/6 c9587f98ee9a019d
                    401 respawn - f3b3f3bbe10fb279
                    end 452 e328158fb43b9a95
                    """),
                Arguments.of("level3-lose", """
                    0 unfrozen SHIP 0c470ca2ee83cc79
                    162 interlude_shown descent 9b5ae4f7e2ec9782
                    554 interlude_shown tunnel d0b1dc8f4d60a9a8
                    1110 interlude_shown well 7679fdbfda3937b8
                    1655 interlude_shown gallery 47c4ecb1aba33c1f
                    2230 interlude_shown vault 5fcf32b785b3d614
                    2751 tow_attached - d40eba98385f3959
                    2751 unfrozen PAYLOAD d40eba98385f3959
                    3044 tow_broken PAYLOAD_CRASHED c9340af0e185d668
                    3044 crash PAYLOAD/WALLS c9340af0e185d668
                    3044 debris_spawned PAYLOAD/6 c9340af0e185d668
                    3064 crash SHIP/WALLS 60953e77e34614b4
                    3064 debris_spawned SHIP/6 60953e77e34614b4
                    3306 respawn - 31d22924c24d1a1e
                    end 3357 ac4e9f844959198d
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
