package spacetow.desktop;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import spacetow.input.InputScript;
import spacetow.trace.Recorder;
import spacetow.trace.RecordingOptions;
import spacetow.trace.Runs;

/** Traces recorded from the fixture scripts for the desktop tests. */
final class TestTraces {
    private TestTraces() {
    }

    static Path fixture(String name) {
        return Path.of(System.getProperty("spacetow.repo.root", "..")).resolve("fixtures/inputs").resolve(name);
    }

    /** Records the first {@code updates} updates (at most the script's length) of level {@code level} played by {@code script}. */
    static Path record(int level, String script, long updates, int keyframeEvery, Path out) throws IOException {
        String text = Files.readString(fixture(script));
        InputScript input = InputScript.parse(script, text);
        Recorder.record(Runs.level(level, script, text, Map.of(), 0), input.frames(), Math.min(updates, input.size()),
                RecordingOptions.defaults().withKeyframeEvery(keyframeEvery), out);
        return out;
    }
}
