package spacetow.golden;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import spacetow.files.OutputFile;
import spacetow.input.FormatException;
import spacetow.input.InputScript;
import spacetow.mcap.McapFormatException;
import spacetow.trace.Branch;
import spacetow.trace.Recorder;
import spacetow.trace.RecordingOptions;
import spacetow.trace.RunInfo;
import spacetow.trace.Runs;
import spacetow.trace.Trace;
import spacetow.trace.TraceFormatException;
import spacetow.trace.TraceReader;
import spacetow.trace.TraceWriteException;

/**
 * What a manifest entry records today: the shipped level, the entry's input script and
 * configuration, with the manifest's recording options. Verification compares a golden against
 * this; an update writes it.
 *
 * <p>A branch ({@link GoldenBranch}) is its parent golden's stored trace continued from the
 * branch's update with the entry's script, exactly as {@code record --from-trace} makes it: the
 * parent's run is resumed at its nearest keyframe and checked against the parent's recorded states
 * up to that update. That work is done when the run is first asked for, not when the entry is read,
 * so counting an entry's updates stays cheap.
 */
final class GoldenRecording {
    private final GoldenRepo repo;
    private final GoldenEntry entry;
    private final InputScript script;
    private final String scriptName;
    private final String scriptText;
    /** The run of an entry from the start; null for a branch, whose run is {@link #branch}'s. */
    private final RunInfo run;
    /** A branch's start, built on first use and used by one recording. */
    private Branch branch;

    private GoldenRecording(GoldenRepo repo, GoldenEntry entry, InputScript script, String scriptName,
            String scriptText, RunInfo run) {
        this.repo = repo;
        this.entry = entry;
        this.script = script;
        this.scriptName = scriptName;
        this.scriptText = scriptText;
        this.run = run;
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
        String name = file.getFileName().toString();
        try {
            InputScript script = InputScript.parse(entry.script(), text);
            RunInfo run = entry.isBranch() ? null
                    : Runs.level(entry.level(), name, text, entry.config(), entry.seed());
            return new GoldenRecording(repo, entry, script, name, text, run);
        } catch (FormatException | IllegalArgumentException e) {
            throw new GoldenException(entry.label() + ": " + e.getMessage(), e);
        }
    }

    /** The run recorded; for a branch this resumes its parent's stored trace (see the class comment). */
    RunInfo run() throws IOException {
        return entry.isBranch() ? branch().run() : run;
    }

    /** The trace's last update: the script's length, after the parent's update for a branch. */
    long lastUpdate() {
        return (entry.isBranch() ? entry.branch().at() : 0) + script.size();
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
        Branch start = entry.isBranch() ? branch() : null; // a missing parent fails before anything is created
        branch = null; // its simulation is consumed by the recording
        Files.createDirectories(out.toAbsolutePath().getParent());
        try {
            if (start == null) {
                Recorder.record(run, script.frames(), script.size(), options, out);
                return;
            }
            try (OutputFile file = OutputFile.claim(out, true, List.of(parentFile()))) {
                Recorder.record(start, script.frames(), options, file, update -> {
                }, Recorder.NEVER);
            }
        } catch (TraceWriteException e) {
            Files.deleteIfExists(e.partial());
            throw e.getCause() instanceof IOException cause ? cause : e;
        }
    }

    /** The branch's start from its parent's stored trace; a missing or unusable parent is a {@link GoldenException}. */
    private Branch branch() throws IOException {
        if (branch != null) {
            return branch;
        }
        GoldenBranch from = entry.branch();
        Path parentFile = parentFile();
        String parentName = repo.relative(parentFile);
        if (!Files.exists(parentFile)) {
            throw new GoldenException(entry.label() + ": its parent " + parentName + " is missing; record the parent"
                    + " first (golden update --only " + from.parent() + ")");
        }
        Trace parent;
        try {
            parent = TraceReader.read(parentFile);
        } catch (McapFormatException | TraceFormatException | FormatException e) {
            throw new GoldenException(entry.label() + ": its parent " + parentName + " is not a readable trace: "
                    + e.getMessage(), e);
        }
        long first = Math.max(1, parent.parentUpdate());
        if (from.at() < first || from.at() > parent.updates()) {
            throw new GoldenException(entry.label() + ": branch.at must be an update of its parent " + parentName
                    + ", from " + first + " to " + parent.updates() + ", but was " + from.at());
        }
        try {
            branch = Branch.of(parent, parentFile, from.at(), scriptName, scriptText);
        } catch (IllegalArgumentException e) {
            throw new GoldenException(entry.label() + ": its parent " + parentName + " " + e.getMessage(), e);
        }
        return branch;
    }

    private Path parentFile() {
        GoldenEntry parent = repo.manifest().entry(entry.branch().parent());
        if (parent == null) {
            throw new GoldenException(entry.label() + ": branch.parent " + entry.branch().parent()
                    + " is not a golden of the manifest");
        }
        return repo.golden(parent);
    }
}
