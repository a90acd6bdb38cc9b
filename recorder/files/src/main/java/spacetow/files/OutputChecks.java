package spacetow.files;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.Collection;
import spacetow.files.OutputRefusedException.Reason;

/**
 * The checks an output passes before it is claimed and again before it is replaced. Each reads a
 * file's status once and decides from it (a name that is a link is read a second time, through
 * the link), since a claim happens once per command and runs before the code is compiled: every
 * status read and every refusal built and caught costs there.
 */
final class OutputChecks {
    private OutputChecks() {
    }

    /**
     * Where the output really goes: through links to the file they lead to, so that the link stays
     * a link and the lock is the same whichever name of the file was given. Refuses a missing
     * folder and an output that exists and is not a regular file (it is never renamed over), before
     * anything is created.
     */
    static Path destination(Path target) throws IOException {
        Path absolute = target.toAbsolutePath();
        Path parent = absolute.getParent();
        if (parent == null || absolute.getFileName() == null) {
            throw new OutputRefusedException(target, Reason.IS_DIRECTORY, target + " is a directory, expected a file name");
        }
        BasicFileAttributes status = statusOf(absolute);
        if (status == null) {
            if (!Files.isDirectory(parent)) {
                throw new OutputRefusedException(target, Reason.NO_DIRECTORY, target + ": directory "
                        + target.getParent() + " does not exist");
            }
            return parent.toRealPath().resolve(absolute.getFileName());
        }
        requireRegularFile(target, absolute, status);
        return absolute.toRealPath();
    }

    /**
     * Before the rename, under the lock: a program that does not take it may have made a file at
     * the output meanwhile, which is renamed over only when it is a regular file and replacing was
     * asked for.
     */
    static void requireStillReplaceable(Path target, Path destination, boolean replace) throws IOException {
        BasicFileAttributes status = statusOf(destination);
        if (status == null) {
            return;
        }
        requireRegularFile(target, destination, status);
        if (!replace) {
            throw exists(target);
        }
    }

    /**
     * Under the lock, of an output whose name was found replaceable: refuses it when it is an
     * input, when it exists and replacing was not asked for, or when it is read-only.
     */
    static void requireAllowed(Path target, Path destination, boolean replace, Collection<Path> inputs)
            throws IOException {
        if (!Files.exists(destination)) {
            return;
        }
        for (Path input : inputs) {
            if (Files.exists(input) && Files.isSameFile(destination, input)) {
                throw new OutputRefusedException(target, Reason.SAME_AS_INPUT, target + " is also an input ("
                        + input + "); refusing to overwrite it");
            }
        }
        if (!replace) {
            throw exists(target);
        }
        if (!Files.isWritable(destination)) {
            throw new OutputRefusedException(target, Reason.NOT_WRITABLE, target + " is read-only; refusing to replace it");
        }
    }

    /** The status of {@code path} itself (a link is not followed), or null when it cannot be read: absent. */
    private static BasicFileAttributes statusOf(Path path) {
        try {
            return Files.readAttributes(path, BasicFileAttributes.class, LinkOption.NOFOLLOW_LINKS);
        } catch (IOException e) {
            return null;
        }
    }

    /** Refuses an existing {@code path} (of status {@code status}) that is not, or through a link does not lead to, a regular file. */
    private static void requireRegularFile(Path target, Path path, BasicFileAttributes status) throws IOException {
        BasicFileAttributes file = status;
        if (status.isSymbolicLink()) {
            file = followed(path);
            if (file == null) {
                throw new OutputRefusedException(target, Reason.NOT_REGULAR_FILE, target
                        + " is a symbolic link to a missing file; refusing to replace it");
            }
        }
        if (file.isDirectory()) {
            throw new OutputRefusedException(target, Reason.IS_DIRECTORY, target + " is a directory, expected a file name");
        }
        if (!file.isRegularFile()) {
            throw new OutputRefusedException(target, Reason.NOT_REGULAR_FILE, target
                    + " is not a regular file (a device, FIFO or socket); refusing to replace it");
        }
    }

    /** The status of the file {@code path} leads to through links, or null when it leads nowhere. */
    private static BasicFileAttributes followed(Path path) {
        try {
            return Files.readAttributes(path, BasicFileAttributes.class);
        } catch (IOException e) {
            return null;
        }
    }

    private static OutputRefusedException exists(Path target) {
        return new OutputRefusedException(target, Reason.EXISTS, target + " already exists");
    }
}
