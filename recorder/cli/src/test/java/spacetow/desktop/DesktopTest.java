package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import spacetow.cli.Main;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;
import spacetow.trace.ReplayResult;
import spacetow.trace.Replayer;
import spacetow.trace.Trace;
import spacetow.trace.TraceReader;

/**
 * The window, end to end, on an X display (a virtual one in CI): {@code play} from its title screen
 * through a scripted flight of level 1 on a stepped clock, the outcome, a restart and quitting,
 * with recordings that replay bit for bit and screenshots compared against stored ones;
 * {@code view} plays a recorded fixture trace, seeks by keys and by a click on the timeline.
 * Screenshots, and each driver's log of its checks, are kept in {@code target/desktop-test/} to look at.
 */
class DesktopTest {
    private static final Path OUT = Path.of("target", "desktop-test");
    private static VirtualDisplay display;

    @BeforeAll
    static void display() throws IOException, InterruptedException {
        display = VirtualDisplay.acquire();
        Files.createDirectories(OUT);
    }

    @AfterAll
    static void closeDisplay() throws InterruptedException {
        if (display != null) {
            display.close();
        }
    }

    @Test
    void aScriptedFlightThroughTheWindowRecordsATraceThatReplaysBitForBit() throws Exception {
        for (String name : List.of("play.mcap", "play-2.mcap")) {
            Files.deleteIfExists(OUT.resolve(name));
        }
        Path config = OUT.resolve("config");
        Path best = config.resolve("spacetow").resolve("best-runs.json");
        Files.deleteIfExists(best);
        Path repo = Path.of(System.getProperty("spacetow.repo.root", "../.."));
        Path script = repo.resolve("fixtures/inputs/level1-complete.txt");
        // A player's own level on the title screen: level 2 renamed.
        Path levelFile = OUT.resolve("my-cave.json");
        Files.writeString(levelFile, Files.readString(repo.resolve("game/src/main/resources/spacetow/levels/level2.json"))
                .replace("Level 2: The Dogleg", "My Cave"));
        ChildJvm.Result run = drive("play-driver.log", Map.of("XDG_CONFIG_HOME", config.toAbsolutePath().toString()),
                List.of("-Dspacetow.desktop.steppedClock=true"), 300, "play", OUT.toString(), script.toString(),
                levelFile.toString());
        assertEquals(0, run.exitCode(), run.output());

        Trace trace = TraceReader.read(OUT.resolve("play.mcap"));
        assertEquals("game", trace.run().kind());
        assertEquals("keyboard", trace.run().inputSource());
        List<InputFrame> frames = InputScript.read(script).frames();
        assertTrue(trace.updates() <= frames.size(), "the level completed within the script");
        assertEquals(frames.subList(0, (int) trace.updates()), trace.inputs(),
                "every key was held for exactly the updates the script says");
        assertTrue(trace.events().values().stream().flatMap(List::stream).anyMatch(e -> e.contains("level_complete")));
        assertReplaysBitForBit(OUT.resolve("play.mcap"));
        assertReplaysBitForBit(OUT.resolve("play-2.mcap"));
        assertEquals(50, TraceReader.read(OUT.resolve("play-2.mcap")).updates());
        assertTrue(Files.readString(best).contains("\"level1\""), "the best run was kept in " + best);

        for (String screen : List.of("title", "flight", "outcome")) {
            Screenshots.assertMatchesStored(OUT.resolve(screen + ".png"), screen);
        }
        for (int[] size : DesktopDriver.SIZES) {
            BufferedImage shot = ImageIO.read(OUT.resolve("play-" + size[0] + "x" + size[1] + ".png").toFile());
            assertTrue(shot.getWidth() > size[0] / 2 && shot.getHeight() > size[1] / 2, "screenshot size");
            assertTrue(distinctColours(shot) > 20, "the screenshot shows a picture, not a blank window");
        }
    }

    /** Replays {@code file} through the replayer and through {@code spacetow replay}: zero divergences. */
    private static void assertReplaysBitForBit(Path file) throws IOException {
        Trace trace = TraceReader.read(file);
        ReplayResult replay = new Replayer(trace).replay();
        assertTrue(replay.matches(), () -> file + ": first divergence: " + replay.divergence());
        assertEquals(trace.updates(), replay.statesCompared());
        StringWriter out = new StringWriter();
        int code = Main.run(new PrintWriter(out, true), new PrintWriter(new StringWriter(), true), "replay",
                file.toString());
        assertEquals(0, code, "spacetow replay: " + out);
        assertTrue(out.toString().contains(": OK"), out.toString());
    }

    @Test
    void viewPlaysARecordedTraceAndSeeksByKeyframes() throws Exception {
        Path file = goldenTrace();
        if (file == null) {
            // No golden traces in this checkout: the first 1100 updates of the level 1 fixture that
            // completes it, recorded here (keyframes at 500 and 1000).
            file = TestTraces.record(1, "level1-complete.txt", 1100, 500, OUT.resolve("level1-complete.mcap"));
        }
        Trace trace = TraceReader.read(file);
        long lastKeyframe = trace.keyframes().lastKey();
        assertTrue(lastKeyframe < trace.updates(), "the fixture ends after its last keyframe");

        ChildJvm.Result run = drive("view-driver.log", Map.of(),
                List.of("-Dtrace.updates=" + trace.updates(), "-Dtrace.lastKeyframe=" + lastKeyframe), 120, "view",
                file.toString(), OUT.toString());
        assertEquals(0, run.exitCode(), run.output());
        assertTrue(distinctColours(ImageIO.read(OUT.resolve("view-keyframe.png").toFile())) > 20);
    }

    /**
     * Runs {@link DesktopDriver} with {@code args} in a JVM of its own on the display; its log goes
     * to {@code OUT/log} also when it runs out of time.
     */
    private static ChildJvm.Result drive(String log, Map<String, String> environment, List<String> jvmOptions,
            long timeoutSeconds, String... args) throws IOException, InterruptedException {
        ChildJvm.Result run;
        try {
            run = ChildJvm.run(display.name(), environment, jvmOptions, DesktopDriver.class.getName(), timeoutSeconds,
                    args);
        } catch (AssertionError timedOut) {
            Files.writeString(OUT.resolve(log), timedOut.getMessage());
            throw timedOut;
        }
        Files.writeString(OUT.resolve(log), run.output());
        return run;
    }

    /** The smallest golden game trace from the start with a keyframe before its end, or null when there is none. */
    private static Path goldenTrace() throws IOException {
        Path golden = Path.of(System.getProperty("spacetow.repo.root", "../..")).resolve("golden");
        if (!Files.isDirectory(golden)) {
            return null;
        }
        List<Path> files;
        try (java.util.stream.Stream<Path> all = Files.walk(golden)) {
            files = all.filter(p -> p.toString().endsWith(".mcap")).sorted(java.util.Comparator.comparingLong(p -> {
                try {
                    return Files.size(p);
                } catch (IOException e) {
                    return Long.MAX_VALUE;
                }
            })).toList();
        }
        for (Path file : files) {
            Trace trace = TraceReader.read(file);
            // From the start of its level (not a branch), since the driver also seeks to update 1.
            if (trace.run().kind().equals("game") && trace.parentUpdate() == 0 && !trace.keyframes().isEmpty()
                    && trace.keyframes().lastKey() < trace.updates()) {
                return file;
            }
        }
        return null;
    }

    /** Distinct colours in a coarse sample of the image. */
    static int distinctColours(BufferedImage image) {
        java.util.TreeSet<Integer> colours = new java.util.TreeSet<>();
        for (int y = 0; y < image.getHeight(); y += 4) {
            for (int x = 0; x < image.getWidth(); x += 4) {
                colours.add(image.getRGB(x, y) & 0xffffff);
            }
        }
        return colours.size();
    }
}
