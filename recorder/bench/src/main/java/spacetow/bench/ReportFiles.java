package spacetow.bench;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import spacetow.files.OutputFile;

/**
 * Writes a report's files into a directory whole or not at all: every file is claimed first,
 * written to a temporary file beside it, and all are renamed into place only when all of them are
 * complete (the study's and the frontier's outputs).
 */
final class ReportFiles {
    /** Writes one file of a report. */
    interface Content {
        void write(OutputStream out) throws IOException;
    }

    private ReportFiles() {
    }

    /** A file holding {@code s} in UTF-8. */
    static Content text(String s) {
        return out -> out.write(s.getBytes(StandardCharsets.UTF_8));
    }

    /**
     * Writes {@code files} (name to content, in order) into {@code dir}, created if missing,
     * replacing earlier files only when {@code replace} is set; returns the files written.
     */
    static List<Path> write(Path dir, boolean replace, Map<String, Content> files) throws IOException {
        Path target = dir.toAbsolutePath();
        Files.createDirectories(target);
        List<OutputFile> claimed = new ArrayList<>();
        try {
            for (String name : files.keySet()) {
                claimed.add(OutputFile.claim(target.resolve(name), replace, List.of()));
            }
            int i = 0;
            for (Content content : files.values()) {
                try (OutputStream out = claimed.get(i++).open()) {
                    content.write(out);
                }
            }
            List<Path> written = new ArrayList<>();
            for (OutputFile file : claimed) {
                file.commit();
                written.add(file.target());
            }
            return written;
        } finally {
            for (OutputFile file : claimed) {
                file.close();
            }
        }
    }
}
