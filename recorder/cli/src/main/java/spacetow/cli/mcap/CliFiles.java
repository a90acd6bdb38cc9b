package spacetow.cli.mcap;

import java.io.IOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import spacetow.cli.ReadLimitsMixin;
import spacetow.cli.UserInputException;
import spacetow.mcap.McapFormatException;
import spacetow.mcap.McapIndexedReader;
import spacetow.mcap.ReadOptions;

/** File handling shared by the mcap commands: one-line errors naming the file. */
final class CliFiles {
    private CliFiles() {
    }

    /** The user-facing error for a failure on {@code file}. */
    static UserInputException error(Path file, IOException e) {
        if (e instanceof McapFormatException) {
            return new UserInputException(file + ": not a valid MCAP file: " + e.getMessage()
                    + ReadLimitsMixin.hint((McapFormatException) e), e);
        } else if (e instanceof NoSuchFileException) {
            return new UserInputException(file + ": no such file", e);
        } else if (e instanceof AccessDeniedException) {
            return new UserInputException(file + ": permission denied", e);
        }
        String reason = e instanceof java.nio.file.FileSystemException f && f.getReason() != null ? f.getReason()
                : e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
        return new UserInputException(file + ": cannot read: " + reason, e);
    }

    static McapIndexedReader openIndexed(Path file, ReadOptions limits) {
        requireFile(file);
        try {
            return McapIndexedReader.open(file, limits);
        } catch (IOException e) {
            throw error(file, e);
        }
    }

    static void requireFile(Path file) {
        if (!Files.exists(file)) {
            throw new UserInputException(file + ": no such file");
        }
        if (!Files.isRegularFile(file)) {
            throw new UserInputException(file + ": not a regular file");
        }
    }
}
