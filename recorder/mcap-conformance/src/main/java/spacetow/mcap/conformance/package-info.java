/**
 * The MCAP conformance-suite runners: the streamed-reader test (a file's records in the suite's
 * JSON form) and the writer test (a variant's data records and features written to a file that
 * must equal the reference byte for byte).
 */
package spacetow.mcap.conformance;
