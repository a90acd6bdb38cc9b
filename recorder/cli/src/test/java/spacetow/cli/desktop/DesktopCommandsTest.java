package spacetow.cli.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.GraphicsEnvironment;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.cli.Main;
import spacetow.input.InputScript;
import spacetow.trace.Recorder;
import spacetow.trace.RecordingOptions;
import spacetow.trace.Runs;

/** The play, view and render commands' exit codes and one-line errors, and render without a display. */
class DesktopCommandsTest {
    @TempDir
    static Path dir;
    private static Path trace;

    record Run(int code, String out, String err) {
    }

    static Run run(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.run(new PrintWriter(out, true), new PrintWriter(err, true), args);
        return new Run(code, out.toString(), err.toString());
    }

    @BeforeAll
    static void record() throws IOException {
        Path script = Path.of(System.getProperty("spacetow.repo.root", "..")).resolve("fixtures/inputs/level2-crash.txt");
        String text = Files.readString(script);
        InputScript input = InputScript.parse(script.getFileName().toString(), text);
        trace = dir.resolve("level2.mcap");
        Recorder.record(Runs.level(2, script.getFileName().toString(), text, Map.of(), 0), input.frames(), 200, RecordingOptions.defaults(), trace);
    }

    @Test
    void renderDrawsOneUpdateToAPngWithoutADisplay() throws Exception {
        Path png = dir.resolve("frame.png");
        // A JVM of its own, headless and without DISPLAY: what the command promises.
        List<String> command = List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Djava.awt.headless=true", "-cp", System.getProperty("java.class.path"), Main.class.getName(), "render",
                trace.toString(), "--update", "150", "--out", png.toString(), "--width", "480", "--height", "270",
                "--debug");
        ProcessBuilder builder = new ProcessBuilder(command).redirectErrorStream(true);
        builder.environment().remove("DISPLAY");
        Process process = builder.start();
        String output = new String(process.getInputStream().readAllBytes());
        assertEquals(0, process.waitFor(), output);
        assertTrue(output.contains("rendered update 150"), output);
        BufferedImage image = ImageIO.read(png.toFile());
        assertEquals(480, image.getWidth());
        assertEquals(270, image.getHeight());
    }

    @Test
    void renderRejectsAnUpdateOutsideTheTraceAndLeavesNoFile() {
        Path png = dir.resolve("none.png");
        Run r = run("render", trace.toString(), "--update", "201", "--out", png.toString());
        assertEquals(2, r.code());
        assertEquals("spacetow: " + trace + ": --update must be from 1 to 200 but was 201", r.err().trim());
        assertFalse(Files.exists(png));
        assertEquals(2, run("render", trace.toString(), "--update", "0", "--out", png.toString()).code());
    }

    @Test
    void renderRejectsAMissingTraceABadSizeAndAMissingDirectory() {
        Run missing = run("render", dir.resolve("nope.mcap").toString(), "--update", "1", "--out",
                dir.resolve("x.png").toString());
        assertEquals(2, missing.code());
        assertEquals("spacetow: " + dir.resolve("nope.mcap") + ": no such file", missing.err().trim());
        Run size = run("render", trace.toString(), "--update", "1", "--out", dir.resolve("x.png").toString(), "--width",
                "2");
        assertEquals(2, size.code());
        assertTrue(size.err().contains("image size must be from 16 to 8192 pixels each way but was 2"), size.err());
        Run noDir = run("render", trace.toString(), "--update", "1", "--out", dir.resolve("no/such/x.png").toString());
        assertEquals(2, noDir.code());
        assertTrue(noDir.err().contains("does not exist"), noDir.err());
    }

    @Test
    void renderRejectsAFileThatIsNotATrace() throws IOException {
        Path junk = dir.resolve("junk.mcap");
        Files.writeString(junk, "not an mcap file");
        Run r = run("render", junk.toString(), "--update", "1", "--out", dir.resolve("j.png").toString());
        assertEquals(2, r.code());
        assertTrue(r.err().startsWith("spacetow: " + junk + ": not a"), r.err());
        assertEquals(1, r.err().trim().lines().count(), "one line");
    }

    @Test
    void renderAndViewRefuseAPlainSceneTrace() throws IOException {
        Path scene = Path.of(System.getProperty("spacetow.repo.root", "..")).resolve("fixtures/scenes/pendulum.json");
        Path sceneTrace = dir.resolve("pendulum.mcap");
        Recorder.record(Runs.scene("pendulum.json", Files.readString(scene), Map.of()), List.of(), 20,
                RecordingOptions.defaults(), sceneTrace);
        String expected = "spacetow: " + sceneTrace + ": run kind is 'scene', expected a game trace (a SpaceTow level"
                + " played from inputs)";
        Run render = run("render", sceneTrace.toString(), "--update", "1", "--out", dir.resolve("s.png").toString());
        assertEquals(2, render.code());
        assertEquals(expected, render.err().trim());
        Run view = run("view", sceneTrace.toString());
        assertEquals(2, view.code());
        assertEquals(expected, view.err().trim());
    }

    @Test
    void playRejectsALevelThatDoesNotExist() {
        Run r = run("play", "--level", "4");
        assertEquals(2, r.code());
        assertEquals("spacetow: --level must be from 1 to 3 but was 4", r.err().trim());
        assertEquals(2, run("play", "--level", "1", "--record", dir.resolve("no/such/dir/p.mcap").toString()).code());
    }

    @Test
    void playChecksItsLevelFileBeforeOpeningAWindow() throws IOException {
        Run both = run("play", "--level", "1", "--level-file", "x.json");
        assertEquals(2, both.code());
        assertEquals("spacetow: --level and --level-file name two levels; give one of them", both.err().trim());

        Run missing = run("play", "--level-file", dir.resolve("missing.json").toString());
        assertEquals(2, missing.code());
        assertEquals("spacetow: level file " + dir.resolve("missing.json") + ": no such file", missing.err().trim());

        Path bad = dir.resolve("bad-level.json");
        Files.writeString(bad, "{\n  \"title\": \"Broken\",\n  \"walls\": 3\n}\n");
        Run damaged = run("play", "--level-file", bad.toString());
        assertEquals(2, damaged.code());
        assertTrue(damaged.err().startsWith("spacetow: bad-level.json:"), damaged.err());
        assertEquals(1, damaged.err().strip().lines().count(), damaged.err());
        assertTrue(damaged.out().isEmpty(), damaged.out());
    }

    @Test
    void playAndViewSayWhyWhenThereIsNoDisplay() {
        if (!GraphicsEnvironment.isHeadless()) {
            return; // a display is available here; DesktopTest drives the windows instead
        }
        Run play = run("play");
        assertEquals(2, play.code());
        assertTrue(play.err().contains("play opens a window and needs a display, but"), play.err());
        Run view = run("view", trace.toString());
        assertEquals(2, view.code());
        assertTrue(view.err().contains("view opens a window and needs a display, but"), view.err());
    }

    /** A DISPLAY that names no server: play explains in one line, render draws anyway (headless). */
    @Test
    void anUnreachableDisplayIsOneLineForPlayAndNoObstacleForRender() throws Exception {
        Path png = dir.resolve("unreachable.png");
        ProcessResult render = child(":97", "render", trace.toString(), "--update", "5", "--out", png.toString());
        assertEquals(0, render.code(), render.output());
        assertTrue(Files.size(png) > 1000);
        ProcessResult play = child(":97", "play");
        assertEquals(2, play.code(), play.output());
        assertEquals("spacetow: play opens a window and needs a display, but the display cannot be reached (DISPLAY is"
                + " ':97'); use 'spacetow render' for pictures without a display", play.output().strip());
    }

    private record ProcessResult(int code, String output) {
    }

    /** Runs the CLI in a child JVM with {@code DISPLAY} set to {@code display}. */
    private ProcessResult child(String display, String... args) throws Exception {
        List<String> command = new java.util.ArrayList<>(List.of(
                Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-cp",
                System.getProperty("java.class.path"), "spacetow.cli.Main"));
        command.addAll(List.of(args));
        Path log = Files.createTempFile(dir, "child", ".log");
        ProcessBuilder builder = new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(log.toFile());
        builder.environment().put("DISPLAY", display);
        Process process = builder.start();
        if (!process.waitFor(60, java.util.concurrent.TimeUnit.SECONDS)) {
            process.destroyForcibly();
        }
        String output = Files.readString(log);
        Files.delete(log);
        return new ProcessResult(process.exitValue(), output);
    }

    @Test
    void viewRejectsAMissingTrace() throws IOException {
        Run r = run("view", dir.resolve("missing.mcap").toString());
        assertEquals(2, r.code());
        assertEquals("spacetow: " + dir.resolve("missing.mcap") + ": no such file", r.err().trim());
        try (Stream<Path> files = Files.list(dir)) {
            assertTrue(files.noneMatch(p -> p.getFileName().toString().endsWith(".tmp")), "no temporary files left");
        }
    }
}
