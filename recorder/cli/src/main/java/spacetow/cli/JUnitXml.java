package spacetow.cli;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import spacetow.trace.diff.HtmlPage;

/**
 * {@code --junit FILE}: the JUnit XML that CI services show as test results (the de facto schema
 * of Ant's and Surefire's reports: one {@code testsuite} of {@code testcase}s, a failed case with
 * a {@code failure} whose message is the one-line story and whose text is the full report).
 * Written to a new temporary file and renamed, so CI never reads half a report.
 */
final class JUnitXml {
    /**
     * One test case.
     *
     * @param failure the one-line failure message, or null when the case passed
     * @param details the full report of a failure ("" when it passed)
     * @param error whether it is an error (unreadable input) rather than a failure
     */
    record Case(String name, String className, double seconds, String failure, String details, boolean error) {
        static Case passed(String name, String className, double seconds) {
            return new Case(name, className, seconds, null, "", false);
        }
    }

    private JUnitXml() {
    }

    /** Checks that {@code file} can be written, before any work is done, and is none of {@code inputs}. */
    static void checkOutput(Path file, List<Path> inputs) {
        Path parent = file.toAbsolutePath().getParent();
        if (parent != null && !Files.isDirectory(parent)) {
            throw new UserInputException("--junit " + file + ": directory " + parent + " does not exist");
        }
        if (Files.isDirectory(file)) {
            throw new UserInputException("--junit " + file + " is a directory, expected a file name");
        }
        Outputs.checkReplaceable("--junit", file, inputs);
    }

    /** Writes the report as the whole of {@code file}, as any output is written (never over one of {@code inputs}). */
    static void write(Path file, List<Path> inputs, String suite, List<Case> cases) {
        Outputs.replaceWhole("--junit", file, inputs, render(suite, cases).getBytes(StandardCharsets.UTF_8));
    }

    static String render(String suite, List<Case> cases) {
        long failures = cases.stream().filter(c -> c.failure() != null && !c.error()).count();
        long errors = cases.stream().filter(c -> c.failure() != null && c.error()).count();
        double total = cases.stream().mapToDouble(Case::seconds).sum();
        StringBuilder sb = new StringBuilder("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        sb.append(String.format(Locale.ROOT, "<testsuite name=\"%s\" tests=\"%d\" failures=\"%d\" errors=\"%d\""
                + " skipped=\"0\" time=\"%.3f\">%n", escape(suite), cases.size(), failures, errors, total));
        for (Case c : cases) {
            sb.append(String.format(Locale.ROOT, "  <testcase name=\"%s\" classname=\"%s\" time=\"%.3f\"",
                    escape(c.name()), escape(c.className()), c.seconds()));
            if (c.failure() == null) {
                sb.append("/>\n");
                continue;
            }
            String tag = c.error() ? "error" : "failure";
            sb.append(">\n    <").append(tag).append(" message=\"").append(escape(c.failure())).append("\">")
                    .append(escape(c.details())).append("</").append(tag).append(">\n  </testcase>\n");
        }
        return sb.append("</testsuite>\n").toString();
    }

    /** XML text or attribute: characters XML 1.0 cannot hold dropped, then markup escaped as for HTML. */
    static String escape(String text) {
        StringBuilder sb = new StringBuilder(text.length());
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            if (c == '\n' || c == '\t' || c >= 0x20 && c != 0xFFFE && c != 0xFFFF) {
                sb.append(c);
            }
        }
        return HtmlPage.escape(sb.toString());
    }
}
