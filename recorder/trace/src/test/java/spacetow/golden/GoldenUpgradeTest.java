package spacetow.golden;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import spacetow.trace.RecordingOptions;
import spacetow.trace.StateRecord;
import spacetow.trace.Trace;
import spacetow.trace.TraceFormat;
import spacetow.trace.TraceReader;
import spacetow.trace.TraceUpgrade;
import spacetow.trace.diff.Tolerance;
import spacetow.trace.diff.TraceDiff;

/**
 * {@code trace upgrade} on every golden: each is recorded in format 1 exactly as the manifest
 * says, upgraded to format 2, and the two read as the same run: every state's body values by
 * their bits and its hash, every input, event and keyframe, the run metadata but its
 * {@code format_version}; and the upgraded trace matches the stored golden.
 */
class GoldenUpgradeTest {
    @TempDir
    Path dir;

    @TestFactory
    Stream<DynamicTest> everyGoldenUpgradesWithEveryStateUnchanged() {
        GoldenRepo repo = GoldenFixtures.repo();
        List<DynamicTest> tests = new ArrayList<>();
        for (GoldenEntry entry : repo.manifest().entries()) {
            tests.add(DynamicTest.dynamicTest(entry.trace(), () -> {
                Path v1 = dir.resolve("v1-" + entry.trace());
                RecordingOptions options = repo.manifest().recording().withFormatVersion(TraceFormat.VERSION_1);
                GoldenRecording.of(repo, entry).record(repo, v1, options);
                Path v2 = dir.resolve("v2-" + entry.trace());
                TraceUpgrade.upgrade(v1, v2);
                Trace before = TraceReader.read(v1);
                Trace after = TraceReader.read(v2);
                assertEquals("1", before.runMetadata().get("format_version"));
                assertEquals("2", after.runMetadata().get("format_version"));
                assertSameRun(before, after);
                Trace stored = TraceReader.read(repo.golden(entry));
                assertTrue(TraceDiff.compare(stored, after, Tolerance.exact(), "stored", "upgraded").same());
            }));
        }
        return tests.stream();
    }

    static void assertSameRun(Trace before, Trace after) {
        assertEquals(before.run(), after.run());
        assertEquals(withoutVersion(before.runMetadata()), withoutVersion(after.runMetadata()));
        assertEquals(before.environment(), after.environment());
        assertEquals(before.inputs(), after.inputs());
        assertEquals(before.states().keySet(), after.states().keySet());
        for (StateRecord state : before.states().values()) {
            StateRecord upgraded = after.states().get(state.update());
            assertEquals(state.hash(), upgraded.hash(), "hash of update " + state.update());
            assertEquals(state.bodies(), upgraded.bodies(), "bodies (by bits) of update " + state.update());
        }
        assertEquals(before.events(), after.events());
        assertEquals(before.keyframes(), after.keyframes());
        assertEquals(before.updates(), after.updates());
    }

    private static Map<String, String> withoutVersion(Map<String, String> metadata) {
        Map<String, String> m = new TreeMap<>(metadata);
        m.remove("format_version");
        return m;
    }

}
