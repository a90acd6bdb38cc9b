package spacetow.bench;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import spacetow.files.OutputFile;

/**
 * Writes a report's files into a directory whole or not at all: every file is claimed first, before
 * the work that makes them ({@link #claim}), so a file that cannot be written (a FIFO, a device, a
 * file another process writes, an earlier report's file without --force) is refused before minutes
 * of measurement; each is written to a temporary file beside it, and all are renamed into place
 * only when all of them are complete (the study's and the frontier's outputs).
 */
final class ReportFiles {
    /** Writes one file of a report. */
    interface Content {
        void write(OutputStream out) throws IOException;
    }

    /** The claimed files of a report, by name, held until it is closed. */
    static final class Claimed implements AutoCloseable {
        private final Map<String, OutputFile> files = new LinkedHashMap<>();

        /**
         * Writes every file of {@code contents} (each one claimed) and renames them all into place
         * once all are complete; returns the files written.
         */
        List<Path> write(Map<String, Content> contents) throws IOException {
            for (Map.Entry<String, Content> content : contents.entrySet()) {
                OutputFile file = files.get(content.getKey());
                if (file == null) {
                    throw new IllegalStateException(content.getKey() + " was not claimed; claimed: " + files.keySet());
                }
                try (OutputStream out = file.open()) {
                    content.getValue().write(out);
                }
            }
            List<Path> written = new ArrayList<>();
            for (String name : contents.keySet()) {
                OutputFile file = files.get(name);
                file.commit();
                written.add(file.target());
            }
            return written;
        }

        @Override
        public void close() throws IOException {
            for (OutputFile file : files.values()) {
                file.close();
            }
        }
    }

    private ReportFiles() {
    }

    /** A file holding {@code s} in UTF-8. */
    static Content text(String s) {
        return out -> out.write(s.getBytes(StandardCharsets.UTF_8));
    }

    /**
     * Claims the files {@code names} in {@code dir}, created if missing, replacing earlier files
     * only when {@code replace} is set; a refusal releases those claimed already.
     */
    static Claimed claim(Path dir, boolean replace, List<String> names) throws IOException {
        Path target = dir.toAbsolutePath();
        Files.createDirectories(target);
        Claimed claimed = new Claimed();
        try {
            for (String name : names) {
                claimed.files.put(name, OutputFile.claim(target.resolve(name), replace, List.of()));
            }
        } catch (IOException | RuntimeException e) {
            claimed.close();
            throw e;
        }
        return claimed;
    }
}
