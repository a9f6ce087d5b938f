// Writes the fuzzer's seed corpus: small flight files made with the project's own writers
// (never the real flights). Usage: flight_corpus_generator OUTPUT_DIR
#include "core/flightdata/flight_file.h"

#include <matio.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <string>

namespace {

constexpr int kSamples = 12;          ///< small files mutate faster
constexpr double kSampleTime = 0.065; ///< s, the lab's controller period

ardrone::io::FlightRecord smallFlight()
{
    ardrone::io::FlightRecord record;
    record.channels = Eigen::MatrixXd::Zero(kSamples, 9);
    for (int i = 0; i < kSamples; ++i) {
        record.time.push_back(i * kSampleTime);
        const double h = i < 2 || i > 9 ? 0.0 : 0.3 + 0.1 * i; // ground, climb, landed
        record.height.push_back(h);
        record.channels(i, 0) = 0.01 * std::sin(i);
        record.channels(i, 8) = h;
    }
    record.signalNames = ardrone::io::labSignalNames();
    record.signalUnits = ardrone::io::labSignalUnits();
    record.heightColumn = ardrone::io::kLabHeightColumn;
    return record;
}

void writePlain(const std::string& path, enum mat_ft version)
{
    mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, version);
    if (!mat)
        return;
    double t[kSamples], data[kSamples * 2];
    for (int i = 0; i < kSamples; ++i) {
        t[i] = i * kSampleTime;
        data[i] = t[i];
        data[kSamples + i] = 0.1 * i;
    }
    std::size_t tDims[2] = {kSamples, 1}, dataDims[2] = {kSamples, 2};
    matvar_t* tVar = Mat_VarCreate("t", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, tDims, t, 0);
    matvar_t* dataVar = Mat_VarCreate("data", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dataDims, data, 0);
    Mat_VarWrite(mat, tVar, MAT_COMPRESSION_NONE);
    Mat_VarWrite(mat, dataVar, MAT_COMPRESSION_NONE);
    Mat_VarFree(tVar);
    Mat_VarFree(dataVar);
    Mat_Close(mat);
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::cerr << "usage: flight_corpus_generator OUTPUT_DIR\n";
        return 2;
    }
    const std::string dir = argv[1];
    using namespace ardrone::io;
    const FlightRecord record = smallFlight();
    MatWriteOptions plain;
    plain.compress = false;
    writeFlightFile(dir + "/lab_structure_with_time.mat", record, plain);
    writeFlightFile(dir + "/lab_structure_with_time_zlib.mat", record);
    MatWriteOptions v73;
    v73.version = MatVersion::Mat73;
    writeFlightFile(dir + "/lab_structure_with_time_v73.mat", record, v73);
    writePlain(dir + "/plain_t_data_v5.mat", MAT_FT_MAT5);
    writePlain(dir + "/plain_t_data_v4.mat", MAT_FT_MAT4);
    writeFlightCsv(dir + "/flight.csv", record);
    return 0;
}
