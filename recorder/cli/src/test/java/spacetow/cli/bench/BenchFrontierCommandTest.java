package spacetow.cli.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static spacetow.cli.CliRun.run;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.cli.CliRun;
import spacetow.cli.ExitCode;

/** {@code spacetow bench frontier}: our points beside a reference engine's, the dominance lines and the files. */
class BenchFrontierCommandTest {
    private static final String HEADER = "engine,scene,rest,us_per_update,quality_name,quality,asleep_at";

    /**
     * A reference point slower and less accurate than anything ours is dominated by every setting
     * run; one that costs nothing and is exact is dominated by none. The costs are not asserted.
     */
    @Test
    void printsWhichOfOurSettingsDominateEachReferencePointAndWritesThePlot(@TempDir Path dir) throws IOException {
        Path csv = dir.resolve("box2d.csv");
        Files.writeString(csv, "# made up for the test\n" + HEADER + "\nbox2d,pyramid,on,1000000,top_drift,10,67\n"
                + "box2d,pyramid,off,0,top_drift,0,-1\nbox2d,rain,on,1,max_overlap,1,1\n");
        Path out = dir.resolve("out");
        CliRun r = run("bench", "frontier", "pyramid", "--quick", "--box2d", csv.toString(), "--out-dir", out.toString());
        assertEquals(ExitCode.OK, r.code(), r.err());
        List<String> lines = r.out().strip().lines().toList();
        assertTrue(lines.contains("scene=pyramid versus=box2d_(sleeping_on) dominated_by=fast,fast_--sleep"), r.out());
        assertTrue(lines.contains("scene=pyramid versus=box2d_(sleeping_off) dominated_by=none"), r.out());
        assertFalse(r.out().contains("scene=rain"), "only the scenes asked for: " + r.out());
        assertTrue(Files.size(out.resolve("pyramid.png")) > 0);
        List<String> rows = Files.readAllLines(out.resolve("frontier.csv"));
        assertEquals("engine,setting,scene,us_per_update,quality_name,quality", rows.get(0));
        assertEquals(5, rows.size(), "two of ours and two of box2d's: " + rows);
    }

    /** A {@code --setting} is run beside the presets, sleeping off and on, and named as given in the dominance line. */
    @Test
    void aGivenSettingIsRunAndNamedInTheDominanceLines(@TempDir Path dir) throws IOException {
        Path csv = dir.resolve("box2d.csv");
        Files.writeString(csv, HEADER + "\nbox2d,cave,on,1000000,max_penetration,10,-1\n");
        Path out = dir.resolve("out");
        CliRun r = run("bench", "frontier", "cave", "--quick", "--setting", "sie/1/1/4/1/this", "--box2d", csv.toString(),
                "--out-dir", out.toString());
        assertEquals(ExitCode.OK, r.code(), r.err());
        assertTrue(r.out().lines().anyMatch(l -> l.startsWith("ours sie/1/1/4/1/this --sleep: scene=cave ")), r.out());
        assertTrue(r.out().lines().toList().contains("scene=cave versus=box2d_(sleeping_on) dominated_by="
                + "fast,fast_--sleep,sie/1/1/4/1/this,sie/1/1/4/1/this_--sleep"), r.out());
        assertEquals(6, Files.readAllLines(out.resolve("frontier.csv")).size(), "four of ours and one of box2d's");
    }

    @Test
    void aMalformedSettingIsBadInputBeforeAnythingRuns(@TempDir Path dir) throws IOException {
        Path csv = dir.resolve("box2d.csv");
        Files.writeString(csv, HEADER + "\n");
        Path out = dir.resolve("out");
        CliRun r = run("bench", "frontier", "cave", "--quick", "--setting", "euler/1/1/4/1/this", "--box2d", csv.toString(),
                "--out-dir", out.toString());
        assertEquals(ExitCode.BAD_INPUT, r.code());
        assertEquals("spacetow: --setting: setting 'euler/1/1/4/1/this': integrator must be sie, heun, rk4 or soft but was 'euler'",
                r.err().strip());
        assertEquals("", r.out());
        assertFalse(Files.exists(out));
    }

    @Test
    void aMalformedReferenceFileIsBadInputNamingFileLineAndValue(@TempDir Path dir) throws IOException {
        Path csv = dir.resolve("box2d.csv");
        Files.writeString(csv, HEADER + "\nbox2d,pyramid,on,fast,top_drift,0.04,67\n");
        Path out = dir.resolve("out");
        CliRun r = run("bench", "frontier", "pyramid", "--quick", "--box2d", csv.toString(), "--out-dir", out.toString());
        assertEquals(ExitCode.BAD_INPUT, r.code());
        assertEquals("spacetow: " + csv + " line 2: us_per_update must be a number but was 'fast'", r.err().strip());
        assertFalse(Files.exists(out));
    }

    @Test
    void aMissingReferenceFileIsBadInput(@TempDir Path dir) {
        Path csv = dir.resolve("none.csv");
        CliRun r = run("bench", "frontier", "--quick", "--box2d", csv.toString(), "--out-dir", dir.resolve("o").toString());
        assertEquals(ExitCode.BAD_INPUT, r.code());
        assertEquals("spacetow: --box2d " + csv + ": no such file", r.err().strip());
    }
}
