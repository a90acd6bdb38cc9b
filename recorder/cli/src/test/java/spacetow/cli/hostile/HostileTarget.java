package spacetow.cli.hostile;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.List;

/**
 * The hostile outputs of the writing side: what can stand at the name a command is told to write
 * to, or beside it. {@link #plant} makes one in a folder; {@link HostileWritersTest} runs every
 * writing command against each. A refused target must be left exactly as it was (a special node
 * still that node, a sentinel file a link leads to unchanged), and nothing may be added beside it.
 */
enum HostileTarget {
    /** A FIFO at the output: opening it to write would block, renaming over it would destroy it. */
    FIFO("is not a regular file (a device, FIFO or socket); refusing to replace it"),
    /** A character device made at the output (as root, {@code mknod} of the null device's numbers). */
    DEVICE("is not a regular file (a device, FIFO or socket); refusing to replace it"),
    /** The system's {@code /dev/null}: replaced, the system breaks. */
    DEV_NULL("is not a regular file (a device, FIFO or socket); refusing to replace it"),
    /** The system's {@code /dev/full}: every write fails. */
    DEV_FULL("is not a regular file (a device, FIFO or socket); refusing to replace it"),
    /** A directory at the output. */
    DIRECTORY("is a directory, expected a file name"),
    /** A symbolic link at the output leading to the sentinel: replacing it was not asked for. */
    LINK_TO_SENTINEL("already exists; pass -f/--force to replace it"),
    /** A symbolic link at the output leading nowhere: writing it would create the file it names. */
    DANGLING_LINK("is a symbolic link to a missing file; refusing to replace it"),
    /** Links to the sentinel at every predictable name beside the output: the command succeeds without following one. */
    PLANTED_TEMPORARIES(null),
    /** A link to the sentinel at the output's lock file name: refused, never followed. */
    PLANTED_LOCK("is a symbolic link; refusing to follow it"),
    /** The output held by another process ({@link HostileCorpus#hold}). */
    HELD("is in use by another process (pid ");

    /** The names a temporary file of {@code NAME} could be guessed to have (the unique ones cannot). */
    static final List<String> TEMPORARY_NAMES = List.of("%s.partial", ".%s.partial", "%s.tmp", ".%s.tmp", "%s.part",
            "%s.new", "%s~");
    /** The file every planted link leads to, and its text, which must never change. */
    static final String SENTINEL = "sentinel.txt";
    static final String SENTINEL_TEXT = "precious: no command may write here";

    private final String refusal;

    HostileTarget(String refusal) {
        this.refusal = refusal;
    }

    /** What the one line of a refusal says, or null when the command must succeed. */
    String refusal() {
        return refusal;
    }

    /** Whether the target stands at the output's own name (a device node of the system stands elsewhere). */
    boolean isSystemNode() {
        return this == DEV_NULL || this == DEV_FULL;
    }

    /** Whether {@code --force} is passed: everything but a plain existing file must be refused even then. */
    boolean forced() {
        return this != LINK_TO_SENTINEL;
    }

    /**
     * Makes this target for an output named {@code name} in {@code folder} (and the sentinel file
     * there; an empty name stands for the folder itself, locked as a whole) and returns the path to give the command as its output, or null when this machine
     * cannot make it (no {@code mkfifo}, no right to {@code mknod}). {@link #HELD} only makes the
     * sentinel: the holder process claims the output.
     */
    Path plant(Path folder, String name) throws IOException, InterruptedException {
        Path sentinel = folder.resolve(SENTINEL);
        if (!Files.exists(sentinel, LinkOption.NOFOLLOW_LINKS)) {
            Files.writeString(sentinel, SENTINEL_TEXT);
        }
        Path out = folder.resolve(name);
        switch (this) {
            case FIFO -> {
                return succeeds("mkfifo", out.toString()) ? out : null;
            }
            case DEVICE -> {
                return succeeds("mknod", out.toString(), "c", "1", "3") && isCharacterDevice(out) ? out : null;
            }
            case DEV_NULL, DEV_FULL -> {
                Path node = Path.of(this == DEV_NULL ? "/dev/null" : "/dev/full");
                return isCharacterDevice(node) ? node : null;
            }
            case DIRECTORY -> Files.createDirectory(out);
            case LINK_TO_SENTINEL -> Files.createSymbolicLink(out, sentinel);
            case DANGLING_LINK -> Files.createSymbolicLink(out, folder.resolve("created-through-the-link"));
            case PLANTED_TEMPORARIES -> {
                for (String pattern : TEMPORARY_NAMES) {
                    Files.createSymbolicLink(folder.resolve(String.format(pattern, name)), sentinel);
                }
            }
            case PLANTED_LOCK -> Files.createSymbolicLink(folder.resolve(name.isEmpty() ? ".lock" : "." + name + ".lock"),
                    sentinel);
            case HELD -> {
            }
            default -> throw new IllegalStateException("unknown target " + this);
        }
        return out;
    }

    /** Whether {@code path} itself (not followed) is a character device. */
    static boolean isCharacterDevice(Path path) throws IOException {
        if (!Files.exists(path, LinkOption.NOFOLLOW_LINKS)) {
            return false;
        }
        int mode = (Integer) Files.getAttribute(path, "unix:mode", LinkOption.NOFOLLOW_LINKS);
        return (mode & 0170000) == 0020000;
    }

    /** Whether {@code path} itself is a FIFO. */
    static boolean isFifo(Path path) throws IOException {
        int mode = (Integer) Files.getAttribute(path, "unix:mode", LinkOption.NOFOLLOW_LINKS);
        return (mode & 0170000) == 0010000;
    }

    private static boolean succeeds(String... command) throws InterruptedException {
        try {
            Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
            p.getInputStream().readAllBytes();
            return p.waitFor() == 0;
        } catch (IOException e) {
            return false;
        }
    }
}
