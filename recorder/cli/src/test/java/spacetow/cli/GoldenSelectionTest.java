package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import spacetow.golden.GoldenEntry;
import spacetow.golden.GoldenManifest;
import spacetow.trace.RecordingOptions;

/** The forms a golden's name may take on the command line, and what is said when none matches. */
class GoldenSelectionTest {
    static final GoldenManifest MANIFEST = new GoldenManifest(1, RecordingOptions.defaults(), List.of(
            entry("level1-complete", 1), entry("level1-crash", 1), entry("level2-crash", 2), entry("level1-crash-coarse", 1)));

    private static GoldenEntry entry(String name, int level) {
        return new GoldenEntry(name + ".mcap", level, "fixtures/inputs/" + name + ".txt", Map.of(), 1, "");
    }

    private static List<String> names(String... only) {
        return GoldenSelection.select(MANIFEST, List.of(only), null, null).stream().map(GoldenEntry::name).toList();
    }

    @Test
    void aNameMayBeWrittenAsTheNameTheFileOrTheTestName() {
        for (String form : new String[] {"level1-crash", "level1-crash.mcap", "golden/level1-crash.mcap",
                "./golden/level1-crash", "level1/level1-crash"}) {
            assertEquals(List.of("level1-crash"), names(form), form);
        }
    }

    @Test
    void globsMatchNamesAndEntriesComeInManifestOrder() {
        assertEquals(List.of("level1-complete", "level1-crash", "level1-crash-coarse"), names("level1-*"));
        assertEquals(List.of("level1-crash", "level2-crash"), names("*-crash"));
        assertEquals(List.of("level1-crash", "level2-crash"), names("level2-crash", "level1-crash", "level1-crash"));
        assertEquals(List.of("level1-crash", "level1-crash-coarse"), names("golden/level1-crash*.mcap"));
    }

    @Test
    void aNameThatMatchesNothingListsTheGoldens() {
        UserInputException e = assertThrows(UserInputException.class, () -> names("level9-*"));
        assertEquals("--only level9-*: no golden has that name; goldens: level1-complete, level1-crash, level2-crash,"
                + " level1-crash-coarse", e.getMessage());
    }
}
