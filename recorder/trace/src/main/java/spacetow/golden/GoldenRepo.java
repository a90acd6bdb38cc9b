package spacetow.golden;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.TreeSet;
import spacetow.files.ExclusiveLock;

/**
 * Where the golden suite's files are: the repository root, {@code golden/} with its manifest, and
 * {@code target/golden-actual/}, where a verification that fails leaves the fresh trace for review
 * (ignored by git, like every {@code target/}).
 */
public final class GoldenRepo {
    /** Set by the {@code ./spacetow} launcher to the checkout it lives in. */
    public static final String ROOT_PROPERTY = "spacetow.repo.root";
    static final String MANIFEST = "manifest.json";
    /** Files in golden/ that are not traces, and the folder of pending recordings. */
    private static final List<String> NOT_TRACES = List.of(MANIFEST, "README.md", GoldenPending.DIR);
    /** The lock file of golden/ (see {@link #lock()}). */
    static final String LOCK = ".lock";

    private final Path root;
    private final GoldenManifest manifest;

    private GoldenRepo(Path root, GoldenManifest manifest) {
        this.root = root;
        this.manifest = manifest;
    }

    /** The repository at {@code root}, with its manifest read and checked. */
    public static GoldenRepo at(Path root) {
        Path dir = root.resolve("golden");
        if (!Files.isDirectory(dir)) {
            throw new GoldenException(root + " has no golden/ directory: not a SpaceTow checkout");
        }
        return new GoldenRepo(root, GoldenManifest.read(dir.resolve(MANIFEST)));
    }

    /**
     * The repository the launcher named ({@value #ROOT_PROPERTY}), else the nearest directory at
     * or above {@code start} that holds {@code golden/manifest.json}.
     */
    public static GoldenRepo locate(Path start) {
        String property = System.getProperty(ROOT_PROPERTY);
        if (property != null && !property.isEmpty()) {
            return at(Path.of(property));
        }
        for (Path p = start.toAbsolutePath().normalize(); p != null; p = p.getParent()) {
            if (Files.isRegularFile(p.resolve("golden").resolve(MANIFEST))) {
                return at(p);
            }
        }
        throw new GoldenException("no golden/manifest.json in " + start.toAbsolutePath().normalize()
                + " or any directory above it: run from a SpaceTow checkout or pass --root");
    }

    public Path root() {
        return root;
    }

    public GoldenManifest manifest() {
        return manifest;
    }

    public Path goldenDir() {
        return root.resolve("golden");
    }

    public Path golden(GoldenEntry entry) {
        return goldenDir().resolve(entry.trace());
    }

    /** Where a failing verification leaves the fresh trace of {@code entry}. */
    public Path actual(GoldenEntry entry) {
        return root.resolve("target").resolve("golden-actual").resolve(entry.trace());
    }

    /** The recordings waiting for review in golden/.pending/. */
    public GoldenPending pending() {
        return new GoldenPending(this);
    }

    /**
     * The entry's input script. Its real path (symbolic links followed) must lie inside the
     * repository: a manifest is data, and must not make a command read files elsewhere.
     */
    public Path script(GoldenEntry entry) {
        Path file = root.resolve(entry.script());
        if (!Files.exists(file)) {
            return file;
        }
        try {
            Path real = file.toRealPath();
            Path realRoot = root.toRealPath();
            if (!real.startsWith(realRoot)) {
                throw new GoldenException(entry.label() + ": input script " + entry.script() + " resolves to " + real
                        + ", outside the repository " + realRoot + ", expected a file inside it");
            }
            return file;
        } catch (IOException e) {
            throw new GoldenException(entry.label() + ": input script " + entry.script() + ": " + e.getMessage(), e);
        }
    }

    /** {@code path} relative to the root, for commands a person can paste. */
    public String relative(Path path) {
        return root.toAbsolutePath().normalize().relativize(path.toAbsolutePath().normalize()).toString();
    }

    /**
     * Takes the lock on golden/ that every command changing it holds for its whole run, so two
     * updates never interleave; refused at once (naming the holder) while another run holds it.
     * Holding it, first finishes an accept that was interrupted after its commit point and drops
     * one interrupted before it ({@link AcceptJournal#recover}).
     */
    public ExclusiveLock lock() throws IOException {
        ExclusiveLock lock = ExclusiveLock.acquire(goldenDir().resolve(LOCK), relative(goldenDir()) + "/");
        try {
            AcceptJournal.recover(this);
        } catch (IOException | RuntimeException e) {
            lock.close();
            throw e;
        }
        return lock;
    }

    /** Files in golden/ that no manifest entry names (sorted), including leftovers of an interrupted update. */
    public List<String> orphans() {
        TreeSet<String> found = new TreeSet<>();
        try (DirectoryStream<Path> files = Files.newDirectoryStream(goldenDir())) {
            for (Path file : files) {
                String name = file.getFileName().toString();
                // Lock files hold no data; one left by a killed run is harmless and goes with the next.
                if (!(name.startsWith(".") && name.endsWith(".lock"))) {
                    found.add(name);
                }
            }
        } catch (IOException e) {
            throw new GoldenException("cannot list " + goldenDir() + ": " + e.getMessage(), e);
        }
        found.removeAll(NOT_TRACES);
        for (GoldenEntry entry : manifest.entries()) {
            found.remove(entry.trace());
        }
        return new ArrayList<>(found);
    }
}
