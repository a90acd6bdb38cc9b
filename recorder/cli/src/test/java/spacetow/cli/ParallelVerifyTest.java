package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.golden.GoldenFixtures;

/** {@code golden verify -j N}: the same report whatever the number of jobs, in manifest order. */
class ParallelVerifyTest {
    @TempDir
    Path dir;

    /** The report without its wall times, which are the only thing allowed to differ. */
    private static String withoutTimes(String out) {
        return out.replaceAll("\\d+\\.\\d s", "T s");
    }

    @Test
    void theReportIsTheSameWithOneJobAndWithSeveral() throws IOException {
        GoldenFixtures.copy(dir, "level3-crash", "level1-crash", "level2-crash");
        Files.delete(dir.resolve("golden/level2-crash.mcap"));
        GoldenCli one = GoldenCli.run(java.util.Map.of(), "golden", "verify", "--root", dir.toString(), "--ci", "-j", "1");
        GoldenCli three = GoldenCli.run(java.util.Map.of(), "golden", "verify", "--root", dir.toString(), "--ci", "-j", "3");
        assertEquals(ExitCode.DIVERGED, one.code(), one.out());
        assertEquals(withoutTimes(one.out()), withoutTimes(three.out()));
        String table = one.out();
        assertTrue(table.indexOf("level1/level1-crash") < table.indexOf("level2/level2-crash")
                && table.indexOf("level2/level2-crash") < table.indexOf("level3/level3-crash"), "manifest order: " + table);
        GoldenCli zero = GoldenCli.run(java.util.Map.of(), "golden", "verify", "--root", dir.toString(), "-j", "0");
        assertEquals(ExitCode.BAD_INPUT, zero.code());
        assertEquals("spacetow: --jobs must be >= 1 but was 0\n", zero.err());
    }
}
