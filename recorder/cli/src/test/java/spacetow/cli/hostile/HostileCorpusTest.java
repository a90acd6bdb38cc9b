package spacetow.cli.hostile;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.cli.CliRun;
import spacetow.cli.ExitCode;

/**
 * Every reading command against every hostile file of {@link HostileCorpus}: refused with one
 * line naming the file and the problem, exit 2, never a stack trace or an out-of-memory. The
 * MCAP files run in one child JVM with {@code -Xmx256m}, so a reader that let a 2 GB bomb decide
 * its memory would die there. (How long each refusal takes is measured by
 * scripts/bench-hostile.sh; the timeout here only catches a hang.)
 */
class HostileCorpusTest {
    /** Every command that reads a trace or MCAP file; {@code %s} is the file. */
    private static final List<String> READERS = List.of("replay %s", "replay %s --from 30", "verify %s", "info %s",
            "diff CLEAN %s", "mcap doctor %s", "mcap cat %s", "mcap info %s", "render %s --update 30 -o PICTURE");

    @TempDir
    static Path dir;

    @BeforeAll
    static void writeCorpus() throws IOException {
        HostileCorpus.write(dir);
    }

    @Test
    void everyReaderRefusesEveryHostileMcapFileInASmallHeap() throws Exception {
        List<String[]> expected = new ArrayList<>();
        List<String> lines = new ArrayList<>();
        for (String[] file : new String[][] {{"bomb-zstd.mcap", "chunk too large in Chunk"},
                {"bomb-lz4.mcap", "chunk too large in Chunk"}, {"bomb-zstd-lying.mcap", "corrupt zstd data in Chunk"},
                {"bomb-lz4-lying.mcap", "corrupt lz4 data in Chunk"},
                {"conflicting-channel.mcap", "redefined differently in Channel"}}) {
            Path path = dir.resolve(file[0]);
            for (String reader : READERS) {
                lines.add(String.format(reader, path).replace("CLEAN", dir.resolve("clean.mcap").toString())
                        .replace("PICTURE", dir.resolve("picture.png").toString())
                        .replace(' ', '\t'));
                expected.add(new String[] {reader + " on " + file[0], file[1]});
            }
            lines.add("mcap\trecover\t" + path + "\t" + dir.resolve(file[0] + ".recovered"));
            expected.add(new String[] {"mcap recover on " + file[0], file[1]});
        }
        List<String> results = runInSmallHeap(lines);
        assertEquals(lines.size(), results.size(), String.join("\n", results));
        for (int i = 0; i < results.size(); i++) {
            String[] r = results.get(i).split("\t", 5);
            String what = expected.get(i)[0] + ": " + results.get(i);
            boolean recover = what.startsWith("mcap recover") && !what.contains("conflicting");
            // A recovery that drops a bomb chunk keeps the rest and says what it lost: exit 3, like any lossy recovery.
            assertEquals(recover ? ExitCode.DIVERGED : ExitCode.BAD_INPUT, Integer.parseInt(r[0]), what);
            if (what.startsWith("verify")) {
                // verify reports in its table: the file's row says why.
                assertTrue(r[4].contains("UNREADABLE") && r[4].contains(expected.get(i)[1]), what);
            } else if (!recover) {
                assertEquals("1", r[2], what);
                assertTrue(r[3].startsWith("spacetow: ") && r[3].length() < 600, what);
                boolean doctor = what.startsWith("mcap doctor");
                assertTrue(doctor ? r[3].contains("problem") : r[3].contains(expected.get(i)[1]), what);
            }
        }
        assertFalse(Files.exists(dir.resolve("conflicting-channel.mcap.recovered")));
        assertFalse(Files.exists(dir.resolve("picture.png")), "render refused every file without writing");
    }

    @Test
    void scriptDeclaringTooManyUpdatesIsRefusedBeforeItIsExpanded() {
        CliRun r = CliRun.run("record", "--level", "1", "--input", dir.resolve("long-script.txt").toString(), "--out",
                dir.resolve("long.mcap").toString());
        assertEquals(ExitCode.BAD_INPUT, r.code());
        assertTrue(r.err().contains("long-script.txt:6:1: script would be longer than 50000000 updates"), r.err());
    }

    @Test
    void oversizedAndOverflowingScenesAreRefusedWithTheirPlace() {
        assertRefused("million-bodies.json", "million-bodies.json:1:");
        assertRefused("million-bodies.json", "the file holds 5000010 JSON values, more than the 5000000 a scene or level"
                + " may hold");
        assertRefused("million-values.json", "million-values.json:1:");
        assertRefused("million-values.json", "the file holds 6000018 JSON values, more than the 5000000");
        assertRefused("oversized.json", "is 63963136 bytes, more than the 62914560 bytes (60 MiB) a scene or input script"
                + " may be");
        assertRefused("deep.json", "deep.json:1:188: nesting 65 levels deep here, more than the 64 levels a scene or"
                + " level may nest");
        assertRefused("long-string.json", "long-string.json:1:45: a string of 21000000 characters, more than the 1000000"
                + " a scene or level may hold in one");
        assertRefused("density-1e308.json", "density-1e308.json:1:174: bodies[0].density 1e308 gives a mass or moment of"
                + " inertia that is not a finite number");
    }

    @Test
    void manifestScriptsOutsideTheRepositoryAreNotRead() {
        for (String repo : List.of("repo-absolute", "repo-dotdot", "repo-symlink")) {
            CliRun r = CliRun.run("golden", "verify", "--root", dir.resolve(repo).toString());
            String printed = r.out() + r.err();
            assertFalse(printed.contains("root:"), repo + " printed the outside file: " + printed);
            // Bad input, refused before anything is recorded (exit 2), however the path escapes.
            assertEquals(ExitCode.BAD_INPUT, r.code(), printed);
            if (repo.equals("repo-symlink")) {
                assertTrue(printed.contains("resolves to /etc/passwd, outside the repository"), printed);
            } else {
                assertTrue(printed.contains("script must be a path relative to the repository root, without '..'"), printed);
            }
        }
    }

    private void assertRefused(String scene, String expected) {
        CliRun r = CliRun.run("sim", dir.resolve(scene).toString(), "--updates", "1", "--out", dir.resolve("x.mcap").toString());
        assertEquals(ExitCode.BAD_INPUT, r.code(), scene + ": " + r.err());
        assertEquals(1, r.err().lines().count(), r.err());
        assertTrue(r.err().contains(expected), scene + ": " + r.err());
    }

    private static List<String> runInSmallHeap(List<String> commandLines) throws Exception {
        Path commands = Files.write(dir.resolve("commands.txt"), commandLines);
        Process p = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-Xmx256m",
                "-cp", System.getProperty("java.class.path"), "-Dspacetow.repo.root=" + System.getProperty("spacetow.repo.root", ".."),
                HostileRunDriver.class.getName(), commands.toString())
                .redirectError(dir.resolve("driver.err").toFile()).start();
        String out = new String(p.getInputStream().readAllBytes());
        assertTrue(p.waitFor(300, TimeUnit.SECONDS), "the readers did not finish within 300 s");
        assertEquals(0, p.exitValue(), "driver died: " + out + Files.readString(dir.resolve("driver.err")));
        return out.lines().toList();
    }
}
