package spacetow.files;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.Collection;
import spacetow.files.OutputRefusedException.Reason;

/** The checks an output passes before it is claimed and again before it is replaced. */
final class OutputChecks {
    private OutputChecks() {
    }

    /**
     * Where the output really goes: through links to the file they lead to, so that the link stays
     * a link and the lock is the same whichever name of the file was given.
     */
    static Path destination(Path target) throws IOException {
        Path absolute = target.toAbsolutePath();
        Path parent = absolute.getParent();
        if (parent == null || absolute.getFileName() == null) {
            throw new OutputRefusedException(target, Reason.IS_DIRECTORY, target + " is a directory, expected a file name");
        }
        if (!Files.isDirectory(parent)) {
            throw new OutputRefusedException(target, Reason.NO_DIRECTORY, target + ": directory "
                    + target.getParent() + " does not exist");
        }
        if (Files.exists(absolute)) {
            return absolute.toRealPath();
        }
        return parent.toRealPath().resolve(absolute.getFileName());
    }

    /** Refuses an output that exists and is not a regular file: it is never renamed over. */
    static void requireReplaceable(Path target, Path destination) throws IOException {
        if (!Files.exists(destination, LinkOption.NOFOLLOW_LINKS)) {
            return;
        }
        if (!Files.exists(destination)) {
            throw new OutputRefusedException(target, Reason.NOT_REGULAR_FILE, target
                    + " is a symbolic link to a missing file; refusing to replace it");
        }
        BasicFileAttributes attributes = Files.readAttributes(destination, BasicFileAttributes.class);
        if (attributes.isDirectory()) {
            throw new OutputRefusedException(target, Reason.IS_DIRECTORY, target + " is a directory, expected a file name");
        }
        if (!attributes.isRegularFile()) {
            throw new OutputRefusedException(target, Reason.NOT_REGULAR_FILE, target
                    + " is not a regular file (a device, FIFO or socket); refusing to replace it");
        }
    }

    /** Refuses an output that is an input, that exists when not replacing, or that cannot be replaced. */
    static void requireAllowed(Path target, Path destination, boolean replace, Collection<Path> inputs)
            throws IOException {
        if (Files.exists(destination)) {
            for (Path input : inputs) {
                if (Files.exists(input) && Files.isSameFile(destination, input)) {
                    throw new OutputRefusedException(target, Reason.SAME_AS_INPUT, target + " is also an input ("
                            + input + "); refusing to overwrite it");
                }
            }
        }
        requireAbsentUnlessReplacing(target, destination, replace);
        if (Files.exists(destination) && !Files.isWritable(destination)) {
            throw new OutputRefusedException(target, Reason.NOT_WRITABLE, target + " is read-only; refusing to replace it");
        }
    }

    static void requireAbsentUnlessReplacing(Path target, Path destination, boolean replace) throws OutputRefusedException {
        if (!replace && Files.exists(destination)) {
            throw new OutputRefusedException(target, Reason.EXISTS, target + " already exists");
        }
    }
}
