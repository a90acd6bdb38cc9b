package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.golden.GoldenFixtures;
import spacetow.mcap.McapTestFiles;

/**
 * {@code -q/--quiet} on every command of the tree: a successful run prints nothing on standard
 * error (no bar, no periodic line, no line per item measured), only its result on standard output.
 * Each command runs once, small (a short script, a prefix of a study, ten fuzz cases); a command
 * added to the tree without a run here fails the test until it gets one.
 */
class QuietTest {
    /** Commands not run here, and why. */
    private static final Map<String, String> NOT_RUN = Map.of(
            "spacetow play", "opens a window (DesktopTest runs it on a display); it shows no progress",
            "spacetow view", "opens a window (DesktopTest runs it on a display); it shows no progress");

    @TempDir
    Path dir;

    @Test
    void everyCommandIsSilentOnStandardErrorWithQuiet() throws IOException {
        Map<String, List<String>> runs = runs();
        List<String> leaves = new ArrayList<>();
        Main.everyCommand(Main.newCommandLine(), c -> {
            if (c.getSubcommands().isEmpty()) {
                leaves.add(c.getCommandSpec().qualifiedName());
            }
        });
        TreeSet<String> missing = new TreeSet<>(leaves);
        missing.removeAll(runs.keySet());
        missing.removeAll(NOT_RUN.keySet());
        assertEquals(new TreeSet<>(), missing, "commands without a quiet run in this test");

        for (Map.Entry<String, List<String>> run : runs.entrySet()) {
            List<String> args = new ArrayList<>(run.getValue());
            args.add("--quiet");
            CliRun r = CliRun.run(args.toArray(String[]::new));
            String command = String.join(" ", args);
            assertEquals(ExitCode.OK, r.code(), command + ": " + r.err());
            assertEquals("", r.err(), command + " --quiet prints nothing on standard error");
        }
    }

    @Test
    void withoutQuietTheStudyReportsEachSceneItMeasured() {
        CliRun r = CliRun.run("bench", "accuracy", "--quick", "--out-dir", dir.resolve("study").toString());
        assertEquals(ExitCode.OK, r.code(), r.err());
        assertTrue(r.err().contains("settings measured"), "the line per scene that --quiet leaves out: " + r.err());
    }

    /** One small successful run of each command, in an order where each finds what the earlier ones made. */
    private Map<String, List<String>> runs() throws IOException {
        Path script = Files.writeString(dir.resolve("short.txt"), "30 up\n");
        Path scene = repo("fixtures/scenes/pendulum.json");
        Path trace = dir.resolve("l1.mcap");
        Path formatOne = dir.resolve("format1.mcap");
        Path root = dir.resolve("repo");
        GoldenFixtures.copy(root, "level1-crash");
        String json = McapTestFiles.corpus().resolve("OneMessage/OneMessage-ch-chx-mx-rch-rsh-st-sum.json").toString();
        String[] golden = {"--root", root.toString(), "--no-ci"};
        Map<String, List<String>> m = new LinkedHashMap<>();
        m.put("spacetow record", List.of("record", "--level", "1", "--input", script.toString(), "-o", trace.toString()));
        m.put("spacetow sim", List.of("sim", scene.toString(), "--updates", "20", "--format-version", "1", "-o",
                formatOne.toString()));
        m.put("spacetow check", List.of("check", scene.toString()));
        m.put("spacetow replay", List.of("replay", trace.toString()));
        m.put("spacetow verify", List.of("verify", trace.toString()));
        m.put("spacetow info", List.of("info", trace.toString()));
        m.put("spacetow diff", List.of("diff", trace.toString(), trace.toString(), "--plot", out("diff.png")));
        m.put("spacetow render", List.of("render", trace.toString(), "--update", "5", "-o", out("frame.png")));
        m.put("spacetow trace upgrade", List.of("trace", "upgrade", formatOne.toString(), out("upgraded.mcap")));
        m.put("spacetow trace upgrade (format 2)", List.of("trace", "upgrade", trace.toString(), out("copied.mcap")));
        m.put("spacetow golden verify", with(List.of("golden", "verify"), golden));
        m.put("spacetow golden update", with(List.of("golden", "update", "--only", "level1-crash"), golden));
        Path goldenScript = Files.copy(script, root.resolve("fixtures/inputs/short.txt"));
        m.put("spacetow golden add", with(List.of("golden", "add", "level1-short", "--level", "1", "--input",
                goldenScript.toString()), golden));
        m.put("spacetow golden add --branch-of", with(List.of("golden", "add", "level1-crash-branch", "--branch-of",
                "level1-crash", "--at", "200", "--input", goldenScript.toString()), golden));
        m.put("spacetow golden pending", with(List.of("golden", "pending"), golden));
        m.put("spacetow golden accept", with(List.of("golden", "accept", "--all"), golden));
        m.put("spacetow golden reject", with(List.of("golden", "reject", "--all"), golden));
        m.put("spacetow golden review", with(List.of("golden", "review"), golden));
        m.put("spacetow mcap info", List.of("mcap", "info", trace.toString()));
        m.put("spacetow mcap doctor", List.of("mcap", "doctor", trace.toString()));
        m.put("spacetow mcap cat", List.of("mcap", "cat", trace.toString(), "--topics", "/events"));
        m.put("spacetow mcap recover", List.of("mcap", "recover", trace.toString(), out("recovered.mcap")));
        m.put("spacetow mcap conformance read", List.of("mcap", "conformance", "read", trace.toString()));
        m.put("spacetow mcap conformance write", List.of("mcap", "conformance", "write", json, "-o", out("c.mcap")));
        m.put("spacetow mcap bench", List.of("mcap", "bench", "--megabytes", "1", "--runs", "1"));
        m.put("spacetow bench accuracy", List.of("bench", "accuracy", "--quick", "--out-dir", out("study")));
        m.put("spacetow bench scene", List.of("bench", "scene", "cave"));
        m.put("spacetow bench update", List.of("bench", "update", "--warmup", "3", "--measured", "2"));
        m.put("spacetow bench extremes", List.of("bench", "extremes", "--only", "degenerate"));
        m.put("spacetow bench long-play", List.of("bench", "long-play", "--minutes", "0.2", "--report-every", "0.1",
                "--crash-every", "5", "--no-trace"));
        m.put("spacetow bench record", List.of("bench", "record", "--rows", "level1", "--preset", "fast", "--runs", "1"));
        m.put("spacetow bench fuzz", List.of("bench", "fuzz", "--cases", "10"));
        m.put("spacetow bench frontier", List.of("bench", "frontier", "cave", "--quick", "--out-dir", out("frontier")));
        m.put("spacetow tune", List.of("tune", repo("fixtures/scenes/tune-stack.json").toString(), "--updates", "60",
                "--rounds", "1"));
        m.put("spacetow completion", List.of("completion", "bash"));
        return m;
    }

    private String out(String name) {
        return dir.resolve(name).toString();
    }

    private static List<String> with(List<String> args, String... more) {
        List<String> all = new ArrayList<>(args);
        all.addAll(List.of(more));
        return all;
    }

    private static Path repo(String relative) {
        return Path.of(System.getProperty("spacetow.repo.root", "../..")).resolve(relative);
    }
}
