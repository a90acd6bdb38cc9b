package spacetow.golden;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.List;
import java.util.TreeSet;
import java.util.function.Consumer;
import spacetow.files.OutputFile;

/**
 * Accepting a pending golden as one atomic step, whose commit point is a single rename of a
 * directory. An accept that adds a golden changes two files, the trace and the manifest; no file
 * system renames two files at once, so both are first staged, with the name of the trace they
 * replace, in {@code golden/.pending/.accepting-NAME.staged/}, and the rename of that directory to
 * {@code .accepting-NAME} commits the accept. Only then are the staged files renamed over
 * {@code golden/NAME.mcap} and {@code golden/manifest.json}, each atomically, and the pending
 * files and the journal removed.
 *
 * <p>Interrupted before the commit, nothing in golden/ has changed and the pending recording is
 * still there: the next run that takes the lock on golden/ drops the staged directory. Interrupted
 * after it, that run finishes the accept (every step is a rename or a removal that is skipped once
 * done), so golden/ never holds a new trace with an old manifest or the other way round. A journal
 * rather than a manifest that names content-addressed traces keeps golden/ as people read it: one
 * trace per golden under its own name.
 */
final class AcceptJournal {
    private static final String PREFIX = ".accepting-";
    private static final String STAGED = ".staged";
    private static final String TRACE = "trace.mcap";
    private static final String MANIFEST = "manifest.json";
    private static final String TARGET = "target";

    private AcceptJournal() {
    }

    /**
     * Makes the pending recording of {@code name} the golden {@code entry} and, when
     * {@code manifestText} is not null, that text the manifest, in one step.
     */
    static void accept(GoldenRepo repo, String name, GoldenEntry entry, String manifestText) throws IOException {
        accept(repo, name, entry, manifestText, step -> {
        });
    }

    /** As above; {@code reached} hears each step as it is done (tests interrupt the accept there). */
    static void accept(GoldenRepo repo, String name, GoldenEntry entry, String manifestText, Consumer<String> reached)
            throws IOException {
        GoldenPending pending = repo.pending();
        Path staged = pending.dir().resolve(PREFIX + name + STAGED);
        Path committed = pending.dir().resolve(PREFIX + name);
        deleteTree(staged);
        stage(staged, pending.trace(name), entry, manifestText);
        reached.accept("staged");
        try {
            Files.move(staged, committed, StandardCopyOption.ATOMIC_MOVE);
        } catch (FileAlreadyExistsException e) {
            throw new GoldenException(repo.relative(committed) + " is an accept that did not finish; run golden accept"
                    + " again, which finishes it first", e);
        }
        reached.accept("committed");
        apply(repo, name, committed, reached);
    }

    /**
     * Fills the staged directory; a failure (a full disk) removes what it staged, so golden/ holds
     * nothing of this accept and the pending recording is as it was.
     */
    private static void stage(Path staged, Path pendingTrace, GoldenEntry entry, String manifestText) throws IOException {
        Files.createDirectory(staged);
        try {
            stageTrace(pendingTrace, staged.resolve(TRACE));
            if (manifestText != null) {
                OutputFile.writeText(staged.resolve(MANIFEST), manifestText);
            }
            OutputFile.writeText(staged.resolve(TARGET), entry.trace());
        } catch (IOException | RuntimeException e) {
            try {
                deleteTree(staged);
            } catch (IOException cleanup) {
                e.addSuppressed(cleanup);
            }
            throw e;
        }
    }

    /**
     * Finishes every accept that was committed and interrupted, and drops every one that was not;
     * returns the names finished. Call it holding the lock on golden/.
     */
    static List<String> recover(GoldenRepo repo) throws IOException {
        Path dir = repo.pending().dir();
        List<String> finished = new ArrayList<>();
        if (!Files.isDirectory(dir)) {
            return finished;
        }
        TreeSet<Path> journals = new TreeSet<>(); // sorted: the same order on every run
        try (DirectoryStream<Path> found = Files.newDirectoryStream(dir, PREFIX + "*")) {
            found.forEach(journals::add);
        }
        for (Path journal : journals) {
            String file = journal.getFileName().toString();
            if (file.endsWith(STAGED)) {
                deleteTree(journal);
            } else {
                String name = file.substring(PREFIX.length());
                apply(repo, name, journal, step -> {
                });
                finished.add(name);
            }
        }
        return finished;
    }

    /** The steps after the commit point, each skipped when already done. */
    private static void apply(GoldenRepo repo, String name, Path journal, Consumer<String> reached) throws IOException {
        Path target = target(repo, journal);
        moveIfPresent(journal.resolve(TRACE), target);
        reached.accept("trace replaced");
        moveIfPresent(journal.resolve(MANIFEST), repo.goldenDir().resolve(GoldenRepo.MANIFEST));
        reached.accept("manifest replaced");
        repo.pending().forget(name);
        deleteTree(journal);
        repo.pending().removeDirIfEmpty();
    }

    /** The golden a journal replaces, which must be a trace directly in golden/. */
    private static Path target(GoldenRepo repo, Path journal) throws IOException {
        String named = Files.readString(journal.resolve(TARGET), StandardCharsets.UTF_8).strip();
        Path target = repo.goldenDir().resolve(named).normalize();
        if (!target.getParent().equals(repo.goldenDir().normalize()) || !named.endsWith(".mcap")) {
            throw new GoldenException(repo.relative(journal) + ": target " + named + " is not a trace in golden/");
        }
        return target;
    }

    /** A hard link to the pending trace (no copy of the data), or a copy where links are not supported. */
    private static void stageTrace(Path pendingTrace, Path staged) throws IOException {
        try {
            Files.createLink(staged, pendingTrace);
        } catch (UnsupportedOperationException | IOException e) {
            Files.copy(pendingTrace, staged);
        }
    }

    private static void moveIfPresent(Path from, Path to) throws IOException {
        if (Files.exists(from)) {
            Files.move(from, to, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
        }
    }

    /** Removes a journal directory and the plain files in it (it holds nothing else). */
    private static void deleteTree(Path dir) throws IOException {
        if (!Files.isDirectory(dir)) {
            return;
        }
        try (DirectoryStream<Path> files = Files.newDirectoryStream(dir)) {
            for (Path file : files) {
                Files.delete(file);
            }
        }
        Files.delete(dir);
    }
}
