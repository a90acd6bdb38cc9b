package crappy.determinism;

import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Finds calls that break the determinism contract (docs/determinism.md) in Java
 * source text. Comments, string and character literals and text blocks are blanked first, so
 * documentation may name a banned call. A line whose comment contains {@code determinism-exempt:}
 * followed by a reason is skipped (for code outside the simulation, such as a benchmark's clock).
 *
 * <p>Hash-ordered collections are banned by type, which a scan can see; iteration itself it cannot.
 * {@code Set.of}/{@code Map.of} stay allowed because they are the natural constant lookup tables,
 * but their iteration order changes from one JVM run to the next: never iterate them.
 */
final class BannedCalls {
    static final String EXEMPT = "determinism-exempt:";

    record Rule(String name, Pattern pattern) {
    }

    record Violation(String file, int line, String rule, String text) {
        @Override
        public String toString() {
            return file + ":" + line + ": " + rule + ": " + text.strip();
        }
    }

    static final List<Rule> RULES = List.of(
            rule("Math transcendental (use DMath)",
                    "\\bMath\\s*\\.\\s*(sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|exp|expm1|log|log10|log1p"
                            + "|pow|hypot|cbrt)\\s*\\("),
            rule("static import of java.lang.Math", "import\\s+static\\s+java\\s*\\.\\s*lang\\s*\\.\\s*Math\\s*\\."),
            rule("Math.random", "\\bMath\\s*\\.\\s*random\\s*\\("),
            rule("ThreadLocalRandom", "\\bThreadLocalRandom\\b"),
            rule("unseeded Random", "\\bnew\\s+Random\\s*\\(\\s*\\)"),
            rule("wall clock", "\\bSystem\\s*\\.\\s*(currentTimeMillis|nanoTime)\\s*\\("),
            rule("wall clock", "\\b(Instant|LocalDateTime|LocalDate|LocalTime|ZonedDateTime|OffsetDateTime)\\s*\\.\\s*now"
                    + "\\s*\\("),
            rule("wall clock", "\\bClock\\s*\\.\\s*system"),
            rule("parallel stream", "\\.\\s*parallelStream\\s*\\("),
            rule("parallel stream", "\\.\\s*parallel\\s*\\(\\s*\\)"),
            rule("hash-ordered collection", "(?<![A-Za-z0-9_$])(HashMap|HashSet|ConcurrentHashMap|IdentityHashMap"
                    + "|WeakHashMap)\\b"),
            rule("hash-ordered collector", "\\bCollectors\\s*\\.\\s*(toSet|toMap|groupingBy|toUnmodifiableSet"
                    + "|toUnmodifiableMap|groupingByConcurrent|toConcurrentMap)\\s*\\("),
            rule("identity hash", "\\bidentityHashCode\\s*\\("));

    private BannedCalls() {
    }

    private static Rule rule(String name, String regex) {
        return new Rule(name, Pattern.compile(regex));
    }

    /** Every violation in {@code source}, reported against {@code file}. */
    static List<Violation> scan(String file, String source) {
        String[] code = blankCommentsAndLiterals(source).split("\n", -1);
        String[] original = source.split("\n", -1);
        List<Violation> out = new ArrayList<>();
        for (int i = 0; i < code.length; i++) {
            if (isExempt(original[i])) {
                continue;
            }
            for (Rule r : RULES) {
                Matcher m = r.pattern().matcher(code[i]);
                if (m.find()) {
                    out.add(new Violation(file, i + 1, r.name(), original[i]));
                }
            }
        }
        return out;
    }

    private static boolean isExempt(String line) {
        int at = line.indexOf(EXEMPT);
        return at >= 0 && !line.substring(at + EXEMPT.length()).isBlank();
    }

    /** The source with comments and literals replaced by spaces, newlines kept, so line numbers hold. */
    static String blankCommentsAndLiterals(String s) {
        StringBuilder out = new StringBuilder(s.length());
        int i = 0;
        int n = s.length();
        while (i < n) {
            char c = s.charAt(i);
            if (s.startsWith("//", i)) {
                while (i < n && s.charAt(i) != '\n') {
                    out.append(' ');
                    i++;
                }
            } else if (s.startsWith("/*", i)) {
                int end = s.indexOf("*/", i + 2);
                end = end < 0 ? n : end + 2;
                blank(s, i, end, out);
                i = end;
            } else if (s.startsWith("\"\"\"", i)) {
                int end = s.indexOf("\"\"\"", i + 3);
                end = end < 0 ? n : end + 3;
                blank(s, i, end, out);
                i = end;
            } else if (c == '"' || c == '\'') {
                int end = i + 1;
                while (end < n && s.charAt(end) != c && s.charAt(end) != '\n') {
                    end += s.charAt(end) == '\\' ? 2 : 1;
                }
                end = Math.min(n, end + 1);
                blank(s, i, end, out);
                i = end;
            } else {
                out.append(c);
                i++;
            }
        }
        return out.toString();
    }

    private static void blank(String s, int from, int to, StringBuilder out) {
        for (int k = from; k < to; k++) {
            out.append(s.charAt(k) == '\n' ? '\n' : ' ');
        }
    }
}
