package spacetow.fuzz;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * Ten thousand seeded mutations of each reader of user files: every case is read or rejected with
 * the documented exception; none throws anything else, runs out of memory or hangs. The per-case
 * bound only catches hangs: it is far above the normal time of a case (well under a millisecond).
 */
class FuzzTest {
    private static final long CASES = 10_000;
    private static final long SEED = 20261213L;
    private static final long HANG_MILLIS = 20_000;

    private static void fuzz(FuzzTarget target) {
        FuzzReport report = new Fuzzer(target, HANG_MILLIS).run(SEED, 0, CASES);
        assertEquals(List.of(), report.failures(), target.name());
        assertEquals(CASES, report.cases());
        // Both outcomes occur, so the mutations neither always break the input nor never do.
        assertTrue(report.rejected() > CASES / 10 && report.accepted() > 10,
                target.name() + ": accepted " + report.accepted() + ", rejected " + report.rejected());
    }

    @Test
    void mcapReadersGiveOnlyTheirDocumentedException() {
        fuzz(new McapTarget());
    }

    @Test
    void levelLoaderGivesOnlyFormatException() {
        fuzz(new LevelTarget());
    }

    @Test
    void inputScriptParserGivesOnlyFormatException() {
        fuzz(new InputScriptTarget());
    }

    @Test
    void aCaseIsReproducibleFromItsNumber() {
        Mutator mutator = new Mutator(new InputScriptTarget().corpus().get(0), true);
        long seed = Fuzzer.caseSeed(SEED, 1234);
        assertEquals(new String(mutator.mutate(seed)), new String(mutator.mutate(seed)));
    }

    @Test
    void aHangIsReportedAsAFailureNamingItsCase() {
        FuzzTarget sleeper = new FuzzTarget() {
            @Override
            public String name() {
                return "sleeper";
            }

            @Override
            public java.util.List<byte[]> corpus() {
                return List.of(new byte[] {1});
            }

            @Override
            public boolean text() {
                return false;
            }

            @Override
            public void exercise(byte[] data) throws Exception {
                Thread.sleep(60_000);
            }

            @Override
            public boolean documented(Throwable failure) {
                return false;
            }
        };
        FuzzReport report = new Fuzzer(sleeper, 100).run(1, 7, 3);
        assertEquals(1, report.failures().size());
        assertTrue(report.failures().get(0).startsWith("case 7 "), report.failures().get(0));
        assertTrue(report.failures().get(0).endsWith("(a hang)"), report.failures().get(0));
    }
}
