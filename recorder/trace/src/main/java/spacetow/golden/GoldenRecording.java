package spacetow.golden;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import spacetow.input.FormatException;
import spacetow.input.InputScript;
import spacetow.trace.Recorder;
import spacetow.trace.RecordingOptions;
import spacetow.trace.RunInfo;
import spacetow.trace.Runs;
import spacetow.trace.TraceWriteException;

/**
 * What a manifest entry records today: the shipped level, the entry's input script and
 * configuration, with the manifest's recording options. Verification compares a golden against
 * this; an update writes it.
 */
final class GoldenRecording {
    private final RunInfo run;
    private final InputScript script;

    private GoldenRecording(RunInfo run, InputScript script) {
        this.run = run;
        this.script = script;
    }

    /** Reads the entry's script and builds its run; a missing script or bad entry is a {@link GoldenException}. */
    static GoldenRecording of(GoldenRepo repo, GoldenEntry entry) {
        Path file = repo.script(entry);
        String text;
        try {
            text = Files.readString(file, StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            throw new GoldenException(entry.label() + ": input script " + entry.script() + ": no such file");
        } catch (IOException e) {
            throw new GoldenException(entry.label() + ": input script " + entry.script() + ": " + e.getMessage(), e);
        }
        try {
            InputScript script = InputScript.parse(entry.script(), text);
            RunInfo run = Runs.level(entry.level(), file.getFileName().toString(), text, entry.config(), entry.seed());
            return new GoldenRecording(run, script);
        } catch (FormatException | IllegalArgumentException e) {
            throw new GoldenException(entry.label() + ": " + e.getMessage(), e);
        }
    }

    RunInfo run() {
        return run;
    }

    long updates() {
        return script.size();
    }

    /** Records the run to {@code out} (atomically: a .partial file renamed when complete). */
    void record(GoldenRepo repo, Path out) throws IOException {
        record(repo, out, repo.manifest().recording());
    }

    /**
     * As above with other recording options (tests: the same run in the other trace format). A
     * write that fails (a full disk) leaves nothing: a golden is recorded again, never recovered,
     * so the partial file a trace otherwise keeps would only clutter golden/; the failure is the
     * write's own error, naming {@code out} and the reason.
     */
    void record(GoldenRepo repo, Path out, RecordingOptions options) throws IOException {
        Files.createDirectories(out.toAbsolutePath().getParent());
        try {
            Recorder.record(run, script.frames(), script.size(), options, out);
        } catch (TraceWriteException e) {
            Files.deleteIfExists(e.partial());
            throw e.getCause() instanceof IOException cause ? cause : e;
        }
    }
}
