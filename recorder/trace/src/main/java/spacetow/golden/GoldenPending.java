package spacetow.golden;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import spacetow.files.OutputFile;
import spacetow.mcap.McapFormatException;
import spacetow.trace.Trace;
import spacetow.trace.TraceFormatException;
import spacetow.trace.TraceReader;
import spacetow.trace.diff.DiffOptions;
import spacetow.trace.diff.DiffReport;
import spacetow.trace.diff.DiffText;
import spacetow.trace.diff.RunOutcome;
import spacetow.trace.diff.TraceDiff;

/**
 * {@code golden/.pending/}: fresh recordings waiting for a person to accept or reject them, as
 * insta's {@code .snap.new} files (ignored by git). {@code NAME.mcap} is what the entry records
 * today; a golden added with {@code golden add} also has {@code NAME.entry.json}, its manifest
 * entry to be, since the manifest lists only accepted goldens.
 *
 * <p>Accepting replaces {@code golden/NAME.mcap} and, for an added golden, the manifest in one
 * atomic step whose commit point is a single rename ({@link AcceptJournal}): a killed accept
 * leaves either nothing changed or an accept that the next command taking the lock finishes.
 */
public final class GoldenPending {
    static final String DIR = ".pending";
    private static final String ENTRY_SUFFIX = ".entry.json";

    private final GoldenRepo repo;

    GoldenPending(GoldenRepo repo) {
        this.repo = repo;
    }

    public Path dir() {
        return repo.goldenDir().resolve(DIR);
    }

    /** Where the pending recording of golden {@code name} is. */
    public Path trace(String name) {
        return dir().resolve(name + ".mcap");
    }

    private Path entryFile(String name) {
        return dir().resolve(name + ENTRY_SUFFIX);
    }

    /** Names with a pending recording, sorted (deterministic listing). */
    public List<String> names() {
        TreeSet<String> names = new TreeSet<>();
        if (!Files.isDirectory(dir())) {
            return List.of();
        }
        try (DirectoryStream<Path> files = Files.newDirectoryStream(dir(), "*.mcap")) {
            for (Path file : files) {
                String f = file.getFileName().toString();
                names.add(f.substring(0, f.length() - ".mcap".length()));
            }
        } catch (IOException e) {
            throw new GoldenException("cannot list " + repo.relative(dir()) + ": " + e.getMessage(), e);
        }
        return new ArrayList<>(names);
    }

    /** Whether {@code name} is a new golden (no manifest entry yet), not a change to one. */
    public boolean isNew(String name) {
        return repo.manifest().entry(name) == null;
    }

    /** The manifest entry of a pending golden: the manifest's own, or the one {@code golden add} left. */
    public GoldenEntry entry(String name) {
        GoldenEntry listed = repo.manifest().entry(name);
        if (listed != null) {
            return listed;
        }
        Path file = entryFile(name);
        if (!Files.isRegularFile(file)) {
            throw new GoldenException(repo.relative(trace(name)) + ": no manifest entry is named " + name
                    + " and there is no " + repo.relative(file) + " from golden add; reject it or add the entry");
        }
        return GoldenManifest.entryFromFile(file);
    }

    /** Reads the pending trace; one that does not read is a {@link GoldenException} naming it. */
    public Trace read(String name) {
        Path file = trace(name);
        if (!Files.isRegularFile(file)) {
            throw new GoldenException(name + " has no pending change (no " + repo.relative(file) + "); pending: "
                    + (names().isEmpty() ? "none" : String.join(", ", names())));
        }
        try {
            return TraceReader.read(file);
        } catch (McapFormatException | TraceFormatException | spacetow.input.FormatException e) {
            throw new GoldenException(repo.relative(file) + " is not a valid trace: " + e.getMessage()
                    + "; reject it (golden reject " + name + ") and verify again", e);
        } catch (IOException e) {
            throw new GoldenException(repo.relative(file) + ": cannot read: " + e.getMessage(), e);
        }
    }

    /** Checks that every name has a readable pending trace and an entry, before anything is changed. */
    public void check(List<String> names) {
        for (String name : names) {
            read(name);
            entry(name);
        }
    }

    /**
     * Makes the pending recording of {@code name} the golden and, for an added golden, lists it in
     * the manifest, in one atomic step ({@link AcceptJournal}). Hold the lock on golden/.
     */
    public void accept(String name) throws IOException {
        accept(name, step -> {
        });
    }

    /** As above; {@code reached} hears each step of the accept (tests interrupt it there). */
    void accept(String name, java.util.function.Consumer<String> reached) throws IOException {
        read(name);
        GoldenEntry entry = entry(name);
        String manifest = null;
        if (isNew(name)) {
            Path file = repo.goldenDir().resolve(GoldenRepo.MANIFEST);
            manifest = GoldenManifest.withEntry(Files.readString(file, StandardCharsets.UTF_8), entry);
        }
        AcceptJournal.accept(repo, name, entry, manifest, reached);
    }

    /**
     * Records the pending change of {@code name} again from what its entry records today: for a
     * branch whose parent has just been accepted, so that the branch starts from the new parent.
     * Hold the lock on golden/.
     */
    public void rerecord(String name) throws IOException {
        read(name);
        GoldenRecording.of(repo, entry(name)).record(repo, trace(name));
    }

    /**
     * {@code names} in the order they are accepted: a parent before its branches (each branch is
     * then recorded again from the accepted parent first), otherwise as given.
     */
    public List<String> acceptOrder(List<String> names) {
        Map<GoldenEntry, String> byEntry = new LinkedHashMap<>();
        for (String name : names) {
            byEntry.put(entry(name), name);
        }
        List<String> ordered = new ArrayList<>();
        for (GoldenEntry e : GoldenOrder.parentsFirst(repo.manifest(), byEntry.keySet())) {
            ordered.add(byEntry.get(e));
        }
        return ordered;
    }

    /** Removes what is left of {@code name}'s pending change once it is accepted. */
    void forget(String name) throws IOException {
        Files.deleteIfExists(trace(name));
        Files.deleteIfExists(entryFile(name));
    }

    /** Drops the pending recording of {@code name} (and its entry to be). */
    public void reject(String name) throws IOException {
        if (!Files.exists(trace(name))) {
            read(name);
        }
        Files.delete(trace(name));
        Files.deleteIfExists(entryFile(name));
        removeDirIfEmpty();
    }

    /**
     * Removes a pending recording made stale by a verification that passed. The folder stays:
     * other goldens verified at the same time may be writing into it.
     */
    void clear(String name) throws IOException {
        Files.deleteIfExists(trace(name));
    }

    /**
     * The pending change of {@code name} against its golden, in exact mode with strict metadata,
     * or null for a new golden (or one whose stored trace is gone).
     */
    public DiffReport diff(String name) {
        Trace fresh = read(name);
        GoldenEntry entry = entry(name);
        Path golden = repo.golden(entry);
        if (isNew(name) || !Files.exists(golden)) {
            return null;
        }
        Trace stored;
        try {
            stored = TraceReader.read(golden);
        } catch (TraceFormatException | spacetow.input.FormatException | IOException e) {
            return null; // an unreadable golden is simply replaced: the change is then a new golden
        }
        return TraceDiff.compare(stored, fresh, DiffOptions.strictExact(), repo.relative(golden),
                repo.relative(trace(name)));
    }

    /** One line of story: what accepting {@code name} would change. */
    public String story(String name) {
        DiffReport report = diff(name);
        if (report == null) {
            return "new golden: " + RunOutcome.of(read(name)).describe();
        }
        return report.same() ? "same as the golden (nothing to accept)" : DiffText.summary(report);
    }

    /**
     * {@code golden add}: records {@code entry} as a pending new golden, with its manifest entry
     * beside it. Refuses a name the manifest or the pending folder already has.
     */
    public void add(GoldenEntry entry) throws IOException {
        if (repo.manifest().entry(entry.name()) != null) {
            throw new GoldenException("golden add " + entry.name() + ": the manifest already has a golden of that name");
        }
        if (Files.exists(trace(entry.name()))) {
            throw new GoldenException("golden add " + entry.name() + ": " + repo.relative(trace(entry.name()))
                    + " is already pending; accept or reject it first");
        }
        GoldenRecording recording = GoldenRecording.of(repo, entry);
        recording.record(repo, trace(entry.name()));
        try {
            writeEntry(entry);
        } catch (IOException | RuntimeException e) {
            // A pending trace without its entry would be neither a new golden nor a change of one.
            Files.deleteIfExists(trace(entry.name()));
            removeDirIfEmpty();
            throw e;
        }
    }

    /** Records the pending entry of a golden to be added (its trace is recorded beside it). */
    void writeEntry(GoldenEntry entry) throws IOException {
        Files.createDirectories(dir());
        OutputFile.writeText(entryFile(entry.name()), GoldenManifest.entryJson(entry) + "\n");
    }

    void removeDirIfEmpty() throws IOException {
        if (Files.isDirectory(dir())) {
            try (DirectoryStream<Path> files = Files.newDirectoryStream(dir())) {
                if (files.iterator().hasNext()) {
                    return;
                }
            }
            Files.delete(dir());
        }
    }
}
